#!/usr/bin/env python3
"""Parallel irregular grids (issue 13), scripts/bench.sh irregular-mpi: meshes
through the MPI pipeline on the Blunt Fin and the combustor (full resolution).

  irregular_mpi_balance.csv   per-rank sweep CPU time max/min (per frame, median over
                              frames), --balance vertices against --balance work, 4 and 8
                              renderers, over a rotation and for one view held; stencils
                              per covered pixel; bytes per frame against the RGBA
                              sub-images a regular leaf would send; bytes held per
                              rank against the whole mesh's
  irregular_mpi_pipelining.csv  frame interval with 4 frames in flight against one
                              at a time; compositing (stencil merge + tree) as a share
                              of the frame; the model's frame time on N nodes
  irregular_mpi_paraview.csv  the same frames through ParaView (mpirun pvbatch, the
                              unstructured volume mapper, RedistributeDataSet, IceT)
                              at equal ranks, image size and view, side by side
and irregular_mpi_balance.png. Every configuration runs once per round, rounds
interleaved; medians are quoted. All ranks oversubscribe this machine's cores, so
CPU times (not wall times) measure the sweep.

usage: bench_irregular_mpi.py PVR DATA_DIR OUT_DIR [--quick] [--only balance|pipelining|paraview]"""
import csv, json, os, shutil, signal, statistics, subprocess, sys, tempfile

pvr, data, out = sys.argv[1:4]
quick = "--quick" in sys.argv[4:]
only = sys.argv[sys.argv.index("--only") + 1] if "--only" in sys.argv else None
rounds = 1 if quick else 3
frames = 3 if quick else 4
size = "256x256" if quick else "384x384"
work = tempfile.mkdtemp(prefix="pvr-bench-irregular-mpi-")
os.makedirs(out, exist_ok=True)
mpirun = ["mpirun", "--oversubscribe"] + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
env = dict(os.environ, OMP_NUM_THREADS="1")

MESHES = {
    "bluntfin": ["plot3d/bluntfinxyz.bin", "plot3d/bluntfinq.bin"],
    "combustor": ["plot3d/combxyz.bin", "plot3d/combq.bin"],
}


def dataset(name):
    xyz, q = (os.path.join(data, f) for f in MESHES[name])
    return [xyz, "--q", q, "--field", "density"]


def tf_for(lo, hi):
    span = hi - lo
    points = [(lo, 0, 0, 1, 0), (lo + 0.3 * span, 0.2, 0.9, 0.3, 0.2), (lo + 0.6 * span, 1, 1, 0, 0.5), (hi, 1, 0, 0, 0.9)]
    return " ".join("{%g %g %g %g %g}" % p for p in points)


def pvr_run(ranks, args, name):
    stats = os.path.join(work, name + ".json")
    cmd = ([] if ranks == 1 else mpirun + ["-np", str(ranks)]) + [pvr, "render"] + args + [
        "--quiet", "--stats", stats, "--out", os.path.join(work, name + "_%03d.png")]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=3600)
    if r.returncode != 0:
        sys.exit("bench: " + " ".join(cmd) + " failed:\n" + r.stderr[-3000:])
    with open(stats) as f:
        return json.load(f)


def renderers(stats):
    return [r for r in stats["ranks"] if r["role"] == "render"]


def median(xs):
    return statistics.median(xs) if xs else float("nan")


def write_csv(name, rows):
    """Writes rows (dicts) to OUT_DIR/name; nothing when a section did not run."""
    if not rows:
        return
    with open(os.path.join(out, name), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


# The whole mesh once, on one process: its bytes, its scalar range, the single-process frame time.
whole = {}
for name in MESHES:
    s = pvr_run(1, dataset(name) + ["--tf", "{0 1 1 1 0.1} {1 1 1 1 0.1}", "--size", "64x64", "--threads", "1"], name + "_probe")
    lo, hi = s["mesh"]["scalar_range"]
    whole[name] = {"bytes": s["memory_bytes"]["mesh"], "tets": s["mesh"]["tetrahedra"], "tf": tf_for(lo, hi)}

# A rotation about Y through 360 degrees (the partition serves every view), or one view held.
VIEWS = {"rotation": ["--rotate", "0,1,0", "0,360:%d" % frames], "one view": ["--rotate", "1,1,0", "30,30.1:%d" % frames]}


def frame_args(name, view="rotation"):
    return dataset(name) + ["--tf", whole[name]["tf"], "--size", size] + VIEWS[view]


# 1. Balance, fragmentation, bytes: tree compositing on one virtualised compositing rank.
balance_rows = []
samples = {}
for rnd in range(rounds if only in (None, "balance") else 0):
    for name in MESHES:
      for view in VIEWS:
        for n in (4, 8):
            for balance in ("vertices", "work"):
                s = pvr_run(n + 3, frame_args(name, view) + ["--cluster", "r,%d" % n, "--cluster", "c,1", "--balance", balance,
                                                             "--discard"], "bal")
                rs = renderers(s)
                per_frame = list(zip(*[[f["render_cpu_seconds"] for f in r["frames"]] for r in rs]))
                ratio = median([max(fr) / max(min(fr), 1e-9) for fr in per_frame])
                stencils = sum(f["fragments_made"] for r in rs for f in r["frames"])
                covered = sum(f["pixels_covered"] for r in rs for f in r["frames"])
                sent = sum(f["fragment_bytes_sent"] for r in rs for f in r["frames"]) / frames
                rgba = sum(16 * f["fragment_footprint_pixels"] for r in rs for f in r["frames"]) / frames
                held = [r["memory_bytes"]["data"] for r in rs]
                target = 1.3 * whole[name]["bytes"] / n + 2 ** 20
                key = (name, view, n, balance)
                samples.setdefault(key, []).append(dict(
                    ratio=ratio, stencils_per_pixel=stencils / max(covered, 1), bytes_sent=sent, rgba_bytes=rgba,
                    max_held=max(held), whole=whole[name]["bytes"], target=target,
                    max_tets=max(r["leaf_content"]["tetrahedra"] for r in rs), min_tets=min(r["leaf_content"]["tetrahedra"] for r in rs),
                    t_r=s["model"]["t_r_seconds"]))
for (name, view, n, balance), xs in samples.items():
    m = lambda k: median([x[k] for x in xs])
    balance_rows.append({"mesh": name, "view": view, "renderers": n, "balance": balance, "tets": whole[name]["tets"],
                         "sweep_cpu_max_over_min": round(m("ratio"), 3),
                         "tets_max_over_min": round(m("max_tets") / max(m("min_tets"), 1), 3),
                         "stencils_per_covered_pixel": round(m("stencils_per_pixel"), 3),
                         "stencil_bytes_per_frame": int(m("bytes_sent")), "rgba_subimage_bytes_per_frame": int(m("rgba_bytes")),
                         "max_rank_bytes": int(m("max_held")), "whole_mesh_bytes": whole[name]["bytes"],
                         "max_rank_over_whole_per_n": round(m("max_held") / (whole[name]["bytes"] / n), 3),
                         "memory_target_bytes": int(m("target")), "rounds": len(xs)})
write_csv("irregular_mpi_balance.csv", balance_rows)

# 2. Frames in flight against one at a time; compositing's share; the model on N nodes.
pipe_rows = []
pipe = {}
for rnd in range(rounds if only in (None, "pipelining") else 0):
    for name in MESHES:
        for flight in (4, 1):
            for compositing in ("tree", "scanlines"):
                layout = ["--cluster", "r,8"] + (["--cluster", "c,1"] if compositing == "tree" else [])
                s = pvr_run(10 + (compositing == "tree"), frame_args(name) + layout + [
                    "--compositing", compositing, "--frames-in-flight", str(flight), "--discard", "--balance", "work"], "pipe")
                rs = renderers(s)
                # CPU times: every rank shares this machine's cores, a cluster's node would not.
                merge = median([max(r["frames"][i].get("merge_seconds", 0) for r in rs) for i in range(frames)])
                sweep = median([max(r["frames"][i]["render_cpu_seconds"] for r in rs) for i in range(frames)])
                tree = s["model"]["t_c_seconds"] * s["model"]["m_levels"]
                pipe.setdefault((name, compositing, flight), []).append(dict(
                    interval=s["timing"]["steady_frame_seconds"], first=s["timing"]["first_frame_latency_seconds"],
                    merge=merge, tree=tree, t_r=sweep, t_r_wall=s["model"]["t_r_seconds"]))
for (name, compositing, flight), xs in pipe.items():
    m = lambda k: median([x[k] for x in xs])
    t_frame_model = m("t_r") + m("merge") + m("tree")
    pipe_rows.append({"mesh": name, "compositing": compositing, "frames_in_flight": flight,
                      "steady_frame_seconds": round(m("interval"), 4), "first_frame_seconds": round(m("first"), 4),
                      "t_r_cpu_seconds": round(m("t_r"), 4), "t_r_wall_seconds": round(m("t_r_wall"), 4),
                      "stencil_merge_seconds": round(m("merge"), 4),
                      "tree_compositing_seconds": round(m("tree"), 4),
                      "compositing_share": round((m("merge") + m("tree")) / max(t_frame_model, 1e-9), 3),
                      "model_frame_seconds_on_8_nodes": round(t_frame_model, 4), "rounds": len(xs)})
write_csv("irregular_mpi_pipelining.csv", pipe_rows)

# 3. ParaView at equal ranks, image and view, in the same rounds as pvr.
pv_rows = []
PV_HANG_SECONDS = 180
PV_TRIES = 3
pvbatch = shutil.which("pvbatch")
xvfb = shutil.which("xvfb-run")
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "paraview_mesh_frames.py")
if only not in (None, "paraview"):
    pass
elif pvbatch and xvfb:
    peer = {}
    for rnd in range(rounds):
        for name in MESHES:
            for ranks in (4, 8):
                pv_json = os.path.join(work, "pv.json")
                xyz, q = (os.path.join(data, f) for f in MESHES[name])
                cmd = [xvfb, "-a", "-s", "-screen 0 1280x1024x24 +extension GLX"] + mpirun + [
                    "-np", str(ranks), pvbatch, script, xyz, q, "density", size, str(frames), pv_json]
                # A ParaView run now and then hangs in MPI, after it warns that remote rendering is
                # not available: rank 0 in an Allreduce of Render()'s redistribution for ordered
                # compositing, the others waiting for its next RMI. A run takes about 30 s here, so
                # after PV_HANG_SECONDS its whole process group is killed and the run tried again;
                # after PV_TRIES hangs the round goes on without it. A run that fails at once is
                # tried again too: one aborted in XOpenDisplay as it started (2026-12-23).
                for attempt in range(1, PV_TRIES + 1):
                    if os.path.exists(pv_json):
                        os.remove(pv_json)
                    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                                            start_new_session=True)
                    try:
                        _, err = proc.communicate(timeout=PV_HANG_SECONDS)
                        if proc.returncode == 0 and os.path.exists(pv_json):
                            break
                        print("bench: ParaView (%s, %d ranks) failed (try %d of %d):\n%s" %
                              (name, ranks, attempt, PV_TRIES, err[-2000:]), file=sys.stderr)
                    except subprocess.TimeoutExpired:
                        os.killpg(proc.pid, signal.SIGKILL)
                        _, err = proc.communicate()
                        err = "timed out after %d s (try %d of %d)\n" % (PV_HANG_SECONDS, attempt, PV_TRIES) + err
                        print("bench: ParaView (%s, %d ranks) hung; killed after %d s" % (name, ranks, PV_HANG_SECONDS),
                              file=sys.stderr)
                if proc.returncode != 0 or not os.path.exists(pv_json):
                    print("bench: ParaView (%s, %d ranks): no run in %d tries; the round goes on without it" %
                          (name, ranks, PV_TRIES), file=sys.stderr)
                    continue
                with open(pv_json) as f:
                    pv = json.load(f)
                # pvr with as many ranks: master, collector and ranks - 2 renderers compositing by binary swap.
                s = pvr_run(ranks, frame_args(name) + ["--compositing", "binary-swap", "--discard", "--balance", "work"], "peer")
                times = [fr["done_seconds"] for fr in s["timing"]["frames"]]
                intervals = [b - a for a, b in zip(times, times[1:])]
                peer.setdefault((name, ranks), []).append(dict(pv=median(pv["frame_seconds"]), pvr=median(intervals),
                                                               pv_cells=pv["cells"], pv_processes=pv.get("processes", 0)))
    for (name, ranks), xs in peer.items():
        m = lambda k: median([x[k] for x in xs])
        pv_rows.append({"mesh": name, "ranks": ranks, "image": size, "frames": frames,
                        "paraview_frame_seconds": round(m("pv"), 4), "pvr_frame_seconds": round(m("pvr"), 4),
                        "paraview_over_pvr": round(m("pv") / max(m("pvr"), 1e-9), 3),
                        "paraview_cells": int(m("pv_cells")), "pvr_tets": whole[name]["tets"],
                        "paraview_processes": int(m("pv_processes")), "rounds": len(xs)})
else:
    print("bench: pvbatch or xvfb-run missing; the ParaView rows are left out", file=sys.stderr)
write_csv("irregular_mpi_paraview.csv", pv_rows)

# The balance plot (from the CSV, so a run of another section keeps it).
balance_csv = os.path.join(out, "irregular_mpi_balance.csv")
if not os.path.exists(balance_csv):
    print("bench: no %s yet; the balance plot is left out" % balance_csv, file=sys.stderr)
    shutil.rmtree(work, ignore_errors=True)
    sys.exit(0)
with open(balance_csv) as f:
    plotted = list(csv.DictReader(f))
for r in plotted:
    r["renderers"] = int(r["renderers"])
    r["sweep_cpu_max_over_min"] = float(r["sweep_cpu_max_over_min"])
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, ax = plt.subplots(figsize=(10, 3.8))
labels = ["%s\n%s, %d" % (r["mesh"], r["view"], r["renderers"]) for r in plotted if r["balance"] == "vertices"]
xs = range(len(labels))
for i, balance in enumerate(("vertices", "work")):
    ys = [r["sweep_cpu_max_over_min"] for r in plotted if r["balance"] == balance]
    ax.bar([x + 0.4 * i for x in xs], ys, width=0.4, label="--balance " + balance)
ax.set_yscale("log")
ax.axhline(1.3, color="grey", linestyle="--", linewidth=1, label="target 1.3")
ax.set_xticks([x + 0.2 for x in xs])
ax.set_xticklabels(labels, fontsize=7)
ax.set_ylabel("sweep CPU time max / min")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(out, "irregular_mpi_balance.png"), dpi=110)
shutil.rmtree(work, ignore_errors=True)
for rows in (balance_rows, pipe_rows, pv_rows):
    for r in rows:
        print(r)
