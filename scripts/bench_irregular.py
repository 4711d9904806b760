#!/usr/bin/env python3
"""The sweep-plane caster's benchmarks (issue 5), all through `pvr render`:

  irregular.csv            Blunt Fin (527x200, as the dissertation) and the combustor:
                           each knob's time per frame (median of 3 rounds, in which every
                           configuration renders 3 frames in turn), us per tetrahedron and
                           per pixel, RMS/max error
                           against the naive reference, bytes per tetrahedron
  irregular_scanlines.csv  active tetrahedra and edges, events and time per scanline
                           (the dissertation's Figures 19 and 20)
  irregular_image_size.csv time against image size N (Blunt Fin)
  irregular_mesh_size.csv  time against mesh size n (TetGen-refined meshes), each slice update
  irregular_lockstep.csv   lock-step and the buckets against the events' sweep on a disparate mesh
and the plots irregular_knobs.png, irregular_scanlines.png, irregular_scaling.png.

usage: bench_irregular.py PVR DATA_DIR OUT_DIR [--quick]"""
import csv, json, math, os, statistics, subprocess, sys, tempfile

import bench_meshes

pvr, data, out = sys.argv[1:4]
quick = "--quick" in sys.argv[4:]
frames = 3 if quick else 7          # frames of the scaling runs
rounds, frames_per_round = (1, 3) if quick else (3, 3)  # the knob table: rounds x frames per configuration
work = tempfile.mkdtemp(prefix="pvr-bench-irregular-")
os.makedirs(out, exist_ok=True)


def run(args):
    r = subprocess.run([pvr] + args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("bench: pvr " + " ".join(args) + " failed:\n" + r.stderr)
    return r


def render(dataset, tf, size, extra, name, n_frames=frames):
    """Renders n_frames of a rotation by 1 degree in all (the same view, for the median); returns stats."""
    stats = os.path.join(work, name + ".json")
    pattern = os.path.join(work, name + "_%d.png")
    run(["render"] + dataset + ["--tf", tf, "--size", size, "--quiet", "--stats", stats, "--out", pattern,
                                "--rotate", "0,1,0", "0,1:%d" % n_frames] + extra)
    with open(stats) as f:
        doc = json.load(f)
    return doc, pattern % 0


def compare(a, b):
    line = run(["compare", a, b]).stdout.split()
    return float(line[line.index("rms") + 1]) * 255, float(line[line.index("max_abs") + 1]) * 255


def tf_for(lo, hi, dense=False):
    """Four control points over the scalar range: clear blue, green, warm, dense red. The
    dense variant reaches its opacities at lower scalars: the Blunt Fin's bulk (density
    about 1) is then half as transparent, rays terminate early and there are 4x fewer
    stretches to integrate."""
    at = lambda f: lo + (hi - lo) * f
    f = (0.085, 0.17, 0.8) if dense else (0.1, 0.25, 1.0)
    return "{%g 0.1 0.2 0.9 0.0} {%g 0.2 0.7 1.0 0.08} {%g 0.9 0.9 0.3 0.3} {%g 1 0.2 0.1 0.6} {%g 1 0.2 0.1 0.6}" % (
        at(0), at(f[0]), at(f[1]), at(f[2]), at(1))


def median_ms(doc):
    return statistics.median(f["wall_seconds"] for f in doc["frames"]) * 1e3


fin = [os.path.join(data, "plot3d/bluntfinxyz.bin"), "--q", os.path.join(data, "plot3d/bluntfinq.bin")]
comb = [os.path.join(data, "plot3d/combxyz.bin"), "--q", os.path.join(data, "plot3d/combq.bin")]

# Configurations: the dissertation's plain sweep (events, balanced tree, one thread) first.
configs = [
    ("plain sweep (events, tree, exact, 1 thread)", ["--slices", "sweep", "--order", "tree", "--threads", "1"]),
    ("events, incremental order, exact, 1 thread", ["--slices", "sweep", "--order", "incremental", "--threads", "1"]),
    ("events, coherent order, exact, 1 thread", ["--slices", "sweep", "--order", "coherent", "--threads", "1"]),
    ("lock-step slices, exact, 1 thread", ["--slices", "lockstep", "--threads", "1"]),
    ("buckets, incremental, exact, 1 thread", ["--threads", "1"]),
    ("buckets, incremental, exact, 2 threads", ["--threads", "2"]),
    ("buckets, exact, 2 threads, no ERT", ["--threads", "2", "--ert", "1"]),
    ("events, incremental, midpoint, 2 threads", ["--slices", "sweep", "--threads", "2", "--integration", "midpoint"]),
    ("buckets, incremental, midpoint, 2 threads", ["--threads", "2", "--integration", "midpoint"]),
    ("buckets, incremental, preintegrated, 2 threads", ["--threads", "2", "--integration", "preintegrated"]),
    ("buckets, incremental, midpoint, 1 thread", ["--threads", "1", "--integration", "midpoint"]),
]
few = [c for c in configs if c[0].startswith(("plain sweep", "buckets, incremental, exact, 2", "events, incremental, midpoint, 2",
                                              "buckets, incremental, midpoint, 2", "buckets, incremental, preintegrated"))]
if quick:
    configs = few

scenes = [("blunt fin 527x200, almost complete coverage (Figure 23), dense TF", fin, "527x200", ["--zoom", "2.8"], True, configs),
          ("blunt fin 527x200, almost complete coverage (Figure 23), translucent TF", fin, "527x200", ["--zoom", "2.8"], False,
           configs),
          ("blunt fin 527x200, framed (zoom 1), translucent TF", fin, "527x200", [], False, few),
          ("combustor 400x300, translucent TF", comb, "400x300", ["--zoom", "1.6"], False, few)]
if quick:
    scenes = scenes[:1]

rows = []
for scene, dataset, size, view, dense, scene_configs in scenes:
    probe, _ = render(dataset, "{0 0 0 0 0} {1 0 0 0 0}", "8x8", view, "probe", 1)
    lo, hi = probe["mesh"]["scalar_range"]
    tf = tf_for(lo, hi, dense)
    ref, ref_png = render(dataset, tf, size, view + ["--reference"], "reference", 1)
    # Rounds: every configuration renders in turn, so that the machine's drift hits all alike.
    times, docs, errors = {}, {}, {}
    for round_ in range(rounds):
        for name, extra in scene_configs:
            doc, png = render(dataset, tf, size, view + extra, "run", frames_per_round)
            times.setdefault(name, []).extend(f["wall_seconds"] * 1e3 for f in doc["frames"])
            docs[name] = doc
            if round_ == 0:
                errors[name] = compare(png, ref_png)
    for name, _ in scene_configs:
        doc, (rms, mx) = docs[name], errors[name]
        f0 = doc["frames"][0]
        w, h = map(int, size.split("x"))
        ms = statistics.median(times[name])
        rows.append({"scene": scene, "image": size, "tf": tf, "config": name, "ms_median": round(ms, 2),
                     "ms_frames": " ".join("%.1f" % t for t in times[name]),
                     "us_per_tet": round(ms * 1e3 / doc["mesh"]["tetrahedra"], 3), "us_per_pixel": round(ms * 1e3 / (w * h), 3),
                     "rms_255": round(rms, 3), "max_255": round(mx, 2), "tetrahedra": doc["mesh"]["tetrahedra"],
                     "pixels_covered": f0["pixels_covered"], "intervals": f0["intervals"],
                     "depth_comparisons": f0["depth_comparisons"], "slices_rebuilt": f0["slices_rebuilt"],
                     "bytes_per_tet": round(doc["memory_bytes"]["bytes_per_tet"], 1), "working_bytes": f0["working_bytes"],
                     "reference_ms": round(ref["frames"][0]["wall_seconds"] * 1e3, 1)})
        print("%-72s %-40s %8.1f ms  rms %.3f/255 max %.1f/255" % (scene, name, ms, rms, mx), flush=True)
with open(os.path.join(out, "irregular.csv"), "w", newline="") as f:
    wr = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    wr.writeheader()
    wr.writerows(rows)

# Figures 19 and 20: per scanline, one thread (the times are the sweep's own).
probe, _ = render(fin, "{0 0 0 0 0} {1 0 0 0 0}", "8x8", [], "probe", 1)
fin_tf = tf_for(*probe["mesh"]["scalar_range"], True)
lines_csv = os.path.join(out, "irregular_scanlines.csv")
run(["render"] + fin + ["--tf", fin_tf, "--size", "527x200", "--zoom", "2.8", "--threads", "1", "--slices", "sweep", "--quiet",
                        "--scanline-stats", lines_csv, "--out", os.path.join(work, "lines.png")])

# Time against image size N (Blunt Fin, the same view).
sizes = [(132, 50), (264, 100), (527, 200), (1054, 400)] + ([] if quick else [(2108, 800)])
size_rows = []
for w, h in sizes:
    for threads in ("1", "2"):
        doc, _ = render(fin, fin_tf, "%dx%d" % (w, h), ["--zoom", "2.8", "--threads", threads], "size")
        f0 = doc["frames"][0]
        size_rows.append({"image": "%dx%d" % (w, h), "pixels": w * h, "threads": threads, "ms_median": round(median_ms(doc), 2),
                          "pixels_covered": f0["pixels_covered"], "intervals": f0["intervals"], "segments": f0["segments"],
                          "events": f0["events"]})
with open(os.path.join(out, "irregular_image_size.csv"), "w", newline="") as f:
    wr = csv.DictWriter(f, fieldnames=list(size_rows[0].keys()))
    wr.writeheader()
    wr.writerows(size_rows)


# TetGen meshes: a torus refined by a volume bound, and a cube holding 40 tiny cubes.
tetgen = lambda name, points, facets, switches, scalar: bench_meshes.tetgen(work, name, points, facets, switches, scalar)
torus_surface, box = bench_meshes.torus_surface, bench_meshes.box


smooth = lambda x, y, z: math.sin(2 * x) + 0.5 * y + 0.3 * z * z
mesh_rows = []
bounds = ["0.01", "0.003", "0.001", "0.0003"] + ([] if quick else ["0.0001"])
pts, facets = torus_surface()
for a in bounds:
    node = tetgen("torus_a" + a.replace(".", "_"), pts, facets, "q1.5a" + a, smooth)
    for slices in ("sweep", "lockstep", "buckets"):
        doc, _ = render([node], tf_for(-1.2, 1.2), "256x256", ["--threads", "1", "--slices", slices], "mesh")
        f0 = doc["frames"][0]
        mesh_rows.append({"mesh": "torus, volume bound " + a, "tetrahedra": doc["mesh"]["tetrahedra"], "slices": slices,
                          "ms_median": round(median_ms(doc), 2), "events": f0["events"], "segments": f0["segments"],
                          "intervals": f0["intervals"], "bytes_per_tet": round(doc["memory_bytes"]["bytes_per_tet"], 1),
                          "box_tree_bytes_per_tet": round(doc["memory_bytes"]["box_tree"] / doc["mesh"]["tetrahedra"], 1)})
with open(os.path.join(out, "irregular_mesh_size.csv"), "w", newline="") as f:
    wr = csv.DictWriter(f, fieldnames=list(mesh_rows[0].keys()))
    wr.writeheader()
    wr.writerows(mesh_rows)

# Lock-step on a disparate mesh: 40 cubes of edge 2e-4 in a band 0.02 high inside a unit cube.
pts, facets = [], []
box(pts, facets, (0, 0, 0), (1, 1, 1))
seed = 3
for k in range(40):
    seed = (seed * 1103515245 + 12345) % 2 ** 31
    x = 0.1 + 0.8 * (seed % 1000) / 1000
    z = 0.1 + 0.8 * ((seed // 1000) % 1000) / 1000
    y = 0.47 + 0.02 * ((seed // 1000000) % 100) / 100
    box(pts, facets, (x, y, z), (x + 2e-4, y + 2e-4, z + 2e-4))
node = tetgen("disparate", pts, facets, "q1.5", lambda x, y, z: math.sin(3 * x) + y + z * z)
lock_rows = []
for side in (32, 64, 128, 256, 512):
    for slices in ("sweep", "lockstep", "buckets"):
        doc, _ = render([node], "{-1 0 0 1 0.05} {3 1 0 0 0.3}", "%dx%d" % (side, side), ["--threads", "1", "--slices", slices], "lock")
        f0 = doc["frames"][0]
        lock_rows.append({"image": "%dx%d" % (side, side), "slices": slices, "ms_median": round(median_ms(doc), 2),
                          "events": f0["events"], "slices_rebuilt": f0["slices_rebuilt"], "tetrahedra": doc["mesh"]["tetrahedra"]})
with open(os.path.join(out, "irregular_lockstep.csv"), "w", newline="") as f:
    wr = csv.DictWriter(f, fieldnames=list(lock_rows[0].keys()))
    wr.writeheader()
    wr.writerows(lock_rows)

# Plots.
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

fig, ax = plt.subplots(figsize=(7, 4.5))
for scene in sorted({r["scene"] for r in rows}):
    sel = [r for r in rows if r["scene"] == scene]
    ax.scatter([r["rms_255"] for r in sel], [r["ms_median"] for r in sel], label=scene)
    for r in sel:
        ax.annotate(r["config"].replace(", ", "\n", 1), (r["rms_255"], r["ms_median"]), fontsize=5)
ax.axhline(100, color="grey", lw=0.5, ls="--")
ax.set_xlabel("RMS error against the reference (1/255)")
ax.set_ylabel("ms per frame (median)")
ax.set_title("Sweep-plane caster: speed against accuracy (this 2-core machine)")
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(out, "irregular_knobs.png"), dpi=120)

with open(lines_csv) as f:
    lines = list(csv.DictReader(f))
fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
rws = [int(l["row"]) for l in lines]
a1.plot(rws, [int(l["active_edges"]) for l in lines], label="active edges")
a1.plot(rws, [int(l["active_tets"]) for l in lines], label="active tetrahedra")
a1.plot(rws, [int(l["events"]) * 10 for l in lines], label="events x 10", lw=0.7)
a1.set_ylabel("count")
a1.legend(fontsize=7)
a1.set_title("Blunt Fin, 527x200, per scanline (Figures 19 and 20)")
a2.plot(rws, [float(l["seconds"]) * 1e3 for l in lines])
a2.set_ylabel("ms per scanline")
a2.set_xlabel("scanline")
fig.tight_layout()
fig.savefig(os.path.join(out, "irregular_scanlines.png"), dpi=120)

fig, (b1, b2, b3) = plt.subplots(1, 3, figsize=(12, 4))
for threads in ("1", "2"):
    sel = [r for r in size_rows if r["threads"] == threads]
    b1.loglog([r["pixels"] for r in sel], [r["ms_median"] for r in sel], "o-", label=threads + " thread(s)")
b1.set_xlabel("image pixels N")
b1.set_ylabel("ms per frame")
b1.set_title("Blunt Fin: time against N")
b1.legend(fontsize=7)
for slices in ("sweep", "lockstep", "buckets"):
    sel = [r for r in mesh_rows if r["slices"] == slices]
    b2.loglog([r["tetrahedra"] for r in sel], [r["ms_median"] for r in sel], "o-", label=slices)
b2.set_xlabel("tetrahedra n")
b2.set_title("Refined tori, 256x256: time against n")
b2.legend(fontsize=7)
for slices in ("sweep", "lockstep", "buckets"):
    sel = [r for r in lock_rows if r["slices"] == slices]
    b3.loglog([int(r["image"].split("x")[0]) for r in sel], [r["ms_median"] for r in sel], "o-", label=slices)
b3.set_xlabel("image side")
b3.set_title("Disparate mesh: lock-step against sweep")
b3.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(out, "irregular_scaling.png"), dpi=120)
print("bench: wrote irregular*.csv and irregular_*.png to " + out)
