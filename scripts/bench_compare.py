#!/usr/bin/python3
"""Two builds side by side (scripts/bench.sh compare REV): one case of each suite
(single-process volume, MPI pipeline, sweep-plane caster, Greedy-Cuts), in 3 (ROUNDS)
interleaved rounds so the machine's drift hits both alike; medians and new/old.

usage: bench_compare.py OLD_PVR NEW_PVR"""
import json, os, statistics, subprocess, sys, tempfile, time
OLD, NEW = sys.argv[1], sys.argv[2]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "..", "shared", "data")
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
neghip = [f"{DATA}/volumes/neghip.slc", "--tf", f"{ROOT}/data/tf/neghip.tf", "--size", "512x512"]
def stats_run(pvr, args, mpi=0):
    with tempfile.TemporaryDirectory() as t:
        cmd = (["mpirun", "--oversubscribe", "-np", str(mpi)] if mpi else []) + [pvr, "render"] + args + [
            "--quiet", "--out", t + "/f%03d.png", "--stats", t + "/s.json"] + (["--discard"] if mpi else [])
        e = dict(env, OMP_NUM_THREADS="1") if mpi else env
        subprocess.run(cmd, check=True, env=e, capture_output=True)
        return json.load(open(t + "/s.json"))
def wall(cmd):
    t0 = time.perf_counter(); subprocess.run(cmd, check=True, capture_output=True, env=env); return time.perf_counter() - t0
FIN = [f"{DATA}/plot3d/bluntfinxyz.bin", "--q", f"{DATA}/plot3d/bluntfinq.bin"]
lo, hi = stats_run(NEW, FIN + ["--tf", "{0 0 0 0 0} {1 0 0 0 0}", "--size", "8x8"])["mesh"]["scalar_range"]
at = lambda f: lo + (hi - lo) * f
FIN_TF = "{%g 0.1 0.2 0.9 0.0} {%g 0.2 0.7 1.0 0.08} {%g 0.9 0.9 0.3 0.3} {%g 1 0.2 0.1 0.6} {%g 1 0.2 0.1 0.6}" % (
    at(0), at(0.085), at(0.17), at(0.8), at(1))
cases = {
  "single process, neghip 512x512 phong, ms/frame": lambda p: statistics.median(
      f["wall_seconds"] for f in stats_run(p, neghip + ["--shading", "phong", "--rotate", "0,1,0", "0,360:12"])["frames"]) * 1e3,
  "mpirun -np 7 r,4 c,1 neghip, steady frame ms": lambda p: stats_run(
      p, neghip + ["--rotate", "0,1,0", "0,360:24", "--cluster", "r,4", "--cluster", "c,1", "--frames-in-flight", "8"], 7)["timing"]["steady_frame_seconds"] * 1e3,
  "blunt fin 527x200 zoom 2.8, 2 threads, ms/frame": lambda p: statistics.median(
      f["wall_seconds"] for f in stats_run(p, FIN + [
          "--size", "527x200", "--zoom", "2.8", "--tf", FIN_TF, "--threads", "2",
          "--rotate", "0,1,0", "0,1:3"])["frames"]) * 1e3,
  "pvr tin fractal 1000x1000 eps 5, s": lambda p: wall([p, "tin", "gen:fractal:1000x1000:1", "--epsilon", "5",
                                                      "--out", os.path.join(tempfile.gettempdir(), "bench-compare.obj"), "--no-check"]),
}
res = {k: {"old": [], "new": []} for k in cases}
ROUNDS = int(os.environ.get("ROUNDS", "3"))
for rnd in range(ROUNDS):
    for k, f in cases.items():
        for name, p in (("old", OLD), ("new", NEW)) if rnd % 2 == 0 else (("new", NEW), ("old", OLD)):
            res[k][name].append(f(p))
    print("round", rnd, {k: (round(v["old"][-1], 2), round(v["new"][-1], 2)) for k, v in res.items()}, flush=True)
print("| case | old | new | new/old |\n|---|---|---|---|")
for k, v in res.items():
    o, n = statistics.median(v["old"]), statistics.median(v["new"])
    print(f"| {k} | {o:.2f} | {n:.2f} | {n / o:.3f} |")
