#!/usr/bin/env python3
"""Time series through the pipeline (issue 37), scripts/bench.sh time.

A series on disk (scripts/make_bench_series.py: an advected-blobs UInt8 image
series and a fixed-mesh .vtu series), the page cache dropped before every run
where this user may (root: /proc/sys/vm/drop_caches):

  time_series.csv  per dataset and layout: the frame interval (median of the
                   intervals between frames done) of the series with no caching
                   rank, cache,1 and cache,2; against the render interval alone
                   (the first step held, the same frames as a rotation) and the
                   read time alone (pvr-load-bench on cold files); the target
                   ratio interval / max(render, read / cache ranks); bytes a
                   caching rank holds (one step), the first frame's latency; and
                   ParaView (mpirun pvbatch, the .pvd reader, for t in times:
                   view.ViewTime = t; Render()) at the same ranks, image and view.

Every configuration runs once per round, rounds interleaved; medians quoted.

usage: bench_time.py PVR LOAD_BENCH VENV_PYTHON OUT_DIR [--quick]"""
import json, os, shutil, statistics, subprocess, sys

pvr, load_bench, venv_python, out = sys.argv[1:5]
quick = "--quick" in sys.argv[5:]
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
steps = 12 if quick else 32
n = 128 if quick else 192
rounds = 1 if quick else 3
size = "256x256" if quick else "384x384"
work = os.path.join(os.path.dirname(pvr), "..", "bench-time-%d-%d" % (steps, n))
mpirun = ["mpirun", "--oversubscribe"] + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
env = dict(os.environ, OMP_NUM_THREADS="1")
sys.path.insert(0, os.path.join(root, "scripts"))
from bench_csv import write_csv  # noqa: E402

if not os.path.exists(os.path.join(work, "wave", "wave.pvd")):
    shutil.rmtree(work, ignore_errors=True)
    subprocess.run([venv_python, os.path.join(root, "scripts", "make_bench_series.py"), work, str(steps), str(n)], check=True)

DATA = {
    "blobs": (os.path.join(work, "blobs", "blobs.pvd"), os.path.join(root, "data", "tf", "blobs.tf"),
              os.path.join(work, "blobs", "step_0000.vti")),
    "wave": (os.path.join(work, "wave", "wave.pvd"), "{40 0 0 1 0} {150 0.2 0.9 0.3 0.3} {250 1 1 0 0.6} {330 1 0 0 0.9}",
             os.path.join(work, "wave", "step_0000.vtu")),
}
# Renderers, compositing and collector as in every row: only the caching ranks change.
LAYOUTS = {"no cache": [], "cache,1": ["--cluster", "cache,1"], "cache,2": ["--cluster", "cache,2"]}
RENDER = ["--cluster", "r,2", "--cluster", "c,1"]


def drop_caches():
    try:
        subprocess.run(["sync"], check=False)
        with open("/proc/sys/vm/drop_caches", "w") as f:
            f.write("3\n")
        return True
    except OSError:
        return False


def ranks(layout):
    return 1 + (len(layout) and int(layout[1].split(",")[1])) + 2 + 1 + 1


def pvr_run(layout, args, name):
    stats = os.path.join(work, name + ".json")
    cmd = mpirun + ["-np", str(ranks(layout)), pvr, "render"] + args + layout + RENDER + [
        "--size", size, "--quiet", "--discard", "--stats", stats, "--out", os.path.join(work, "f%04d.png")]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=3600)
    if r.returncode != 0:
        sys.exit("bench: " + " ".join(cmd) + " failed:\n" + r.stderr[-3000:])
    with open(stats) as f:
        return json.load(f)


def paraview_run(series, count):
    if not shutil.which("pvbatch") or not shutil.which("xvfb-run"):
        return None
    result = os.path.join(work, "paraview.json")
    cmd = ["xvfb-run", "-a", "-s", "+extension GLX -screen 0 1024x768x24"] + mpirun + ["-np", "3", "pvbatch",
           os.path.join(root, "scripts", "paraview_series_frames.py"), series, size, str(count), result]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=3600)
    if r.returncode != 0:
        print("bench: ParaView failed:\n" + r.stderr[-2000:], file=sys.stderr)
        return None
    with open(result) as f:
        return json.load(f)


def median_interval(times):
    gaps = sorted(b - a for a, b in zip(times, times[1:]))
    return gaps[len(gaps) // 2] if gaps else 0.0


samples = {}
cold = drop_caches()
for r in range(rounds):
    for name, (series, tf, first) in DATA.items():
        args_tf = ["--tf", tf]
        # Render alone: the first step held, as many frames, one view turned a little each frame.
        drop_caches()
        alone = pvr_run([], [first] + args_tf + ["--rotate", "0,1,0", "0,1:%d" % steps], "alone")
        samples.setdefault((name, "render alone"), []).append(
            {"interval": alone["timing"]["steady_frame_seconds"], "latency": alone["timing"]["first_frame_latency_seconds"]})
        # Read alone: the first steps read one after another from a cold page cache, as a series reads them.
        files = sorted(os.path.join(os.path.dirname(series), f) for f in os.listdir(os.path.dirname(series))
                       if f.startswith("step_"))[: min(8, steps)]
        drop_caches()
        lines = subprocess.run([load_bench, *files, "--rounds", "1"], capture_output=True, text=True, check=True).stdout
        reads = [(float(row.split(",")[2]), int(row.split(",")[3])) for row in lines.strip().splitlines()[1:]]
        samples.setdefault((name, "read alone"), []).append(
            {"interval": statistics.median(s for s, _ in reads), "bytes": reads[0][1]})
        for label, layout in LAYOUTS.items():
            drop_caches()
            s = pvr_run(layout, [series] + args_tf, name + "_" + label.replace(",", ""))
            samples.setdefault((name, label), []).append(
                {"interval": s["timing"]["steady_frame_seconds"], "latency": s["timing"]["first_frame_latency_seconds"],
                 "partitions": s["series"]["partitions"]})
        if name == "blobs":
            drop_caches()
            pv = paraview_run(series, steps)
            if pv:
                samples.setdefault((name, "ParaView"), []).append(
                    {"interval": statistics.median(pv["frame_seconds"]), "latency": pv["first_seconds"]})

rows = []
for name in DATA:
    med = lambda label, key: statistics.median(x[key] for x in samples[(name, label)]) if (name, label) in samples else None
    render, read = med("render alone", "interval"), med("read alone", "interval")
    for label in ["render alone", "read alone", *LAYOUTS, "ParaView"]:
        if (name, label) not in samples:
            continue
        interval = med(label, "interval")
        cache = {"cache,1": 1, "cache,2": 2}.get(label, 1)
        row = {"dataset": name, "steps": steps, "size": size, "layout": label, "frame_interval_ms": round(1e3 * interval, 2)}
        if label in LAYOUTS:
            bound = max(render, read / cache)
            row.update({"target_ms": round(1e3 * bound, 2), "ratio_to_target": round(interval / bound, 3),
                        "first_frame_s": round(med(label, "latency"), 3), "partitions": med(label, "partitions")})
        if label == "read alone":
            row["bytes_per_step"] = samples[(name, label)][0]["bytes"]
        rows.append(row)
os.makedirs(out, exist_ok=True)
columns = ["dataset", "steps", "size", "layout", "frame_interval_ms", "target_ms", "ratio_to_target", "first_frame_s",
           "partitions", "bytes_per_step"]
write_csv(out, "time_series.csv", [{c: row.get(c, "") for c in columns} for row in rows])
print("page cache dropped between runs" if cold else "page cache NOT dropped (not root): reads are warm")
for row in rows:
    print(row)
