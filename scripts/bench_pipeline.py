#!/usr/bin/python3
"""Pipeline benchmarks (scripts/bench.sh pipeline): runs mpirun pvr render with
--stats and --discard, writes CSV files and plots to docs/bench/.

1. Figures 5/6: per-rank render CPU time on neghip, 8 leaves, content vs naive.
2. Figures 13/14: per-frame wall time of a 72-frame rotation of the generated
   512x512x1024 volume at 400x400 for several rendering/compositing configurations.
3. Pipelined (8 frames in flight) vs one frame at a time; first-frame latency;
   the performance model's prediction beside the measurement.
4. Compositing strategies side by side: the tree (one virtualised compositing
   rank, and a full compositing cluster) against binary swap, on neghip and the
   generated 512x512x1024 volume with 4 and 8 renderers; steady frame interval
   and first-frame latency, medians of interleaved rounds.

usage: bench_pipeline.py OUT_DIR [--quick] [--only balance|rotation|compositing]
"""
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PVR = os.environ.get("PVR", os.path.join(ROOT, "build", "bin", "pvr"))
NEGHIP = os.path.join(ROOT, "..", "shared", "data", "volumes", "neghip.slc")
OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "docs", "bench")
QUICK = "--quick" in sys.argv
ONLY = sys.argv[sys.argv.index("--only") + 1] if "--only" in sys.argv else None


def run(ranks, args):
    with tempfile.TemporaryDirectory() as tmp:
        stats = os.path.join(tmp, "s.json")
        cmd = ["mpirun", "--oversubscribe", "-np", str(ranks)]
        if os.geteuid() == 0:
            cmd.append("--allow-run-as-root")
        cmd += [PVR, "render"] + args + ["--quiet", "--discard", "--out", os.path.join(tmp, "f%03d.png"),
                                         "--stats", stats]
        env = dict(os.environ, OMP_NUM_THREADS="1")
        subprocess.run(cmd, check=True, env=env, timeout=1800)
        with open(stats) as f:
            return json.load(f)


def renderers(stats):
    return [r for r in stats["ranks"] if r["role"] == "render"]


def balance_figure():
    frames = 4 if QUICK else 16
    rows = []
    for balance in ("content", "naive"):
        s = run(11, [NEGHIP, "--tf", os.path.join(ROOT, "data/tf/neghip.tf"), "--size", "512x512",
                     "--rotate", "0,1,0", f"0,360:{frames}", "--cluster", "r,8", "--cluster", "c,1",
                     "--balance", balance])
        for r in renderers(s):
            cpu = statistics.median(f["render_cpu_seconds"] for f in r["frames"])
            rows.append({"balance": balance, "rank": r["rank"], "leaf": r["leaf"],
                         "full_supervoxels": r["full_supervoxels"], "median_render_cpu_ms": cpu * 1e3})
    with open(os.path.join(OUT, "pipeline_balance.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    summary = {}
    for ax, balance in zip(axes, ("naive", "content")):
        sel = [r for r in rows if r["balance"] == balance]
        cpu = [r["median_render_cpu_ms"] for r in sel]
        ax.bar([r["leaf"] for r in sel], cpu, color="tab:orange" if balance == "naive" else "tab:blue")
        ax2 = ax.twinx()
        ax2.plot([r["leaf"] for r in sel], [r["full_supervoxels"] for r in sel], "k.-", label="full supervoxels")
        ax.set_title(f"{balance}: slowest/fastest {max(cpu) / min(cpu):.2f}")
        ax.set_xlabel("rendering rank (BSP leaf)")
        summary[balance] = max(cpu) / min(cpu)
    axes[0].set_ylabel("render CPU ms per frame (median)")
    fig.suptitle("neghip, 8 leaves: per-rank work, equal volume vs content-based (cf. Figures 5/6)")
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "pipeline_balance.png"), dpi=100)
    return summary


def rotation_figure():
    big = "gen:blobs:128x128x256" if QUICK else "gen:blobs:512x512x1024"
    frames = 12 if QUICK else 72
    configs = [("r,2 c,1", 5, ["--cluster", "r,2", "--cluster", "c,1"]),
               ("r,4 c,1", 7, ["--cluster", "r,4", "--cluster", "c,1"]),
               ("r,4 c,3", 9, ["--cluster", "r,4", "--cluster", "c,3"]),
               ("r,2x2 groups", 7, ["--cluster", "r,2", "--group", "0,1", "--cluster", "c,1", "--group", "0"])]
    pipelining = [("pipelined (8 in flight, 4 tokens)", ["--frames-in-flight", "8", "--tokens", "4"]),
                  ("one frame at a time", ["--frames-in-flight", "1", "--tokens", "1"])]
    rows, series = [], {}
    base = [big, "--tf", os.path.join(ROOT, "data/tf/blobs.tf"), "--size", "400x400", "--rotate", "0,1,0",
            f"0,360:{frames}"]
    for name, ranks, args in configs:
        for mode, extra in pipelining:
            if mode != pipelining[0][0] and name != "r,4 c,1":
                continue
            s = run(ranks, base + args + extra)
            t = s["timing"]
            done = [f["done_seconds"] for f in t["frames"]]
            intervals = [b - a for a, b in zip(done, done[1:])]
            slowest = statistics.median(
                max(f["render_wall_seconds"] for r in renderers(s) for f in r["frames"] if f["frame"] == i)
                for i in range(frames) if any(f["frame"] == i for r in renderers(s) for f in r["frames"]))
            model = s["model"]
            rows.append({"config": name, "ranks": ranks, "mode": mode,
                         "first_frame_s": t["first_frame_latency_seconds"], "steady_frame_s": t["steady_frame_seconds"],
                         "slowest_renderer_s": slowest, "steady_over_slowest": t["steady_frame_seconds"] / slowest,
                         "model_first_frame_s": model["predicted_first_frame_seconds"],
                         "model_t_r_s": model["t_r_seconds"], "model_t_c_s": model["t_c_seconds"],
                         "model_m": model["m_levels"], "rle_ratio": t["rle_ratio"],
                         "cluster_memory_predicted": model["memory_per_cluster"][0]["predicted_bytes"],
                         "cluster_memory_measured": model["memory_per_cluster"][0]["measured_bytes"]})
            series[f"{name}, {mode}"] = intervals
            print(rows[-1], flush=True)
    with open(os.path.join(OUT, "pipeline_rotation.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    fig, ax = plt.subplots(figsize=(10, 5))
    for label, intervals in series.items():
        ax.plot(range(1, len(intervals) + 1), [i * 1e3 for i in intervals], label=label, lw=1)
    ax.set_xlabel("frame")
    ax.set_ylabel("ms since the previous frame (at the collector)")
    ax.set_title(f"{big} at 400x400, {frames}-frame rotation on 2 cores (cf. Figures 13/14)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "pipeline_rotation.png"), dpi=100)


def compositing_figure():
    rounds = 1 if QUICK else 3
    datasets = [("neghip", [NEGHIP, "--tf", os.path.join(ROOT, "data/tf/neghip.tf"), "--size", "512x512"], 36),
                ("blobs 512x512x1024", ["gen:blobs:128x128x256" if QUICK else "gen:blobs:512x512x1024", "--tf",
                                        os.path.join(ROOT, "data/tf/blobs.tf"), "--size", "400x400"], 24)]
    strategies = [("tree, c,1", lambda p: (p + 3, ["--cluster", f"r,{p}", "--cluster", "c,1"])),
                  ("tree, c (one rank a node)", lambda p: (2 * p + 1, ["--cluster", f"r,{p}", "--cluster", "c"])),
                  ("binary-swap", lambda p: (p + 2, ["--cluster", f"r,{p}", "--compositing", "binary-swap"]))]
    measured = {}
    for rnd in range(rounds):  # interleaved: every configuration once per round
        for dname, dargs, frames in datasets:
            for p in (4, 8):
                for sname, layout in strategies:
                    ranks, largs = layout(p)
                    s = run(ranks, dargs + ["--rotate", "0,1,0", f"0,360:{frames}", "--frames-in-flight", "8"] + largs)
                    t = s["timing"]
                    composite = [f["composite_seconds"] for r in s["ranks"] if "compositing" in r
                                 for f in r["compositing"]["frames"]]
                    measured.setdefault((dname, p, sname), []).append(
                        (t["steady_frame_seconds"], t["first_frame_latency_seconds"],
                         sum(composite) / frames if composite else 0.0, ranks))
                    print(rnd, dname, p, sname, measured[(dname, p, sname)][-1], flush=True)
    rows = []
    for (dname, p, sname), runs in measured.items():
        rows.append({"dataset": dname, "renderers": p, "strategy": sname, "ranks": runs[0][3], "rounds": len(runs),
                     "steady_frame_ms": round(statistics.median(r[0] for r in runs) * 1e3, 2),
                     "first_frame_ms": round(statistics.median(r[1] for r in runs) * 1e3, 2),
                     "composite_cpu_ms_per_frame": round(statistics.median(r[2] for r in runs) * 1e3, 2)})
    with open(os.path.join(OUT, "pipeline_compositing.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, metric, label in zip(axes, ("steady_frame_ms", "first_frame_ms"), ("frame interval, ms", "first-frame latency, ms")):
        names = [f"{d}\n{p} renderers" for d, _, _ in datasets for p in (4, 8)]
        width = 0.8 / len(strategies)
        for k, (sname, _) in enumerate(strategies):
            values = [next(r[metric] for r in rows if r["dataset"] == d and r["renderers"] == p and r["strategy"] == sname)
                      for d, _, _ in datasets for p in (4, 8)]
            ax.bar([i + k * width for i in range(len(names))], values, width, label=sname)
        ax.set_xticks([i + width for i in range(len(names))])
        ax.set_xticklabels(names, fontsize=8)
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
    fig.suptitle(f"Compositing strategies on 2 cores (medians of {rounds} interleaved rounds)")
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "pipeline_compositing.png"), dpi=100)
    return rows


def main():
    os.makedirs(OUT, exist_ok=True)
    if ONLY in (None, "balance"):
        print("balance (slowest/fastest render CPU):", balance_figure(), flush=True)
    if ONLY in (None, "rotation"):
        rotation_figure()
    if ONLY in (None, "compositing"):
        for row in compositing_figure():
            print(row, flush=True)
    print(f"pipeline benchmarks in {OUT}")


if __name__ == "__main__":
    main()
