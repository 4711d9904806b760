#!/usr/bin/env python3
"""Cost per unit of work as the work grows (scripts/bench.sh scaling).

usage: bench_scaling.py PVR DATA_DIR OUT_DIR [--quick]

  scaling_regular.csv  the regular caster on gen:blobs at 128^3, 256^3, 512^3 and
                       512x512x1024, 512x512 images, 4 views of a rotation: time per
                       frame against the trilinear samples taken (ns a sample)
  scaling_sweep.csv    the sweep on TetGen-refined tori (256x256) and on the Blunt Fin
                       at strides 4, 2 and 1 (527x200, the Figure 23 view): time per
                       frame against the stretches of rays integrated (ns a stretch;
                       the face slices, events and activations beside them:
                       the default slice update, the buckets, has no events,
                       and its activations count the work that replaces them)
Each row: the median of 3 rounds, in which every size renders in turn (one
thread per core, the defaults otherwise); and the plot scaling.png."""
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile

import bench_meshes
from bench_csv import write_csv

pvr, data, out = sys.argv[1:4]
quick = "--quick" in sys.argv[4:]
rounds = 1 if quick else 3
work = tempfile.mkdtemp(prefix="pvr-bench-scaling-")
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def render(dataset, tf, size, extra, frames_spec):
    stats = os.path.join(work, "stats.json")
    r = subprocess.run([pvr, "render"] + dataset + ["--tf", tf, "--size", size, "--quiet", "--stats", stats,
                                                    "--out", os.path.join(work, "f%d.exr")] + frames_spec + extra,
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("bench: pvr render " + " ".join(dataset) + " failed:\n" + r.stderr)
    with open(stats) as f:
        return json.load(f)


def mesh_tf(lo, hi):
    at = lambda f: lo + (hi - lo) * f
    return "{%g 0.1 0.2 0.9 0.0} {%g 0.2 0.7 1.0 0.08} {%g 0.9 0.9 0.3 0.3} {%g 1 0.2 0.1 0.6} {%g 1 0.2 0.1 0.6}" % (
        at(0), at(0.1), at(0.25), at(1.0), at(1))


volumes = ["gen:blobs:128", "gen:blobs:256"] + ([] if quick else ["gen:blobs:512", "gen:blobs:512x512x1024"])
blobs_tf = os.path.join(root, "data/tf/blobs.tf")
fin = [os.path.join(data, "plot3d/bluntfinxyz.bin"), "--q", os.path.join(data, "plot3d/bluntfinq.bin")]
pts, facets = bench_meshes.torus_surface()
smooth = lambda x, y, z: math.sin(2 * x) + 0.5 * y + 0.3 * z * z
meshes = [("torus, volume bound " + a, [bench_meshes.tetgen(work, "torus" + a.replace(".", "_"), pts, facets, "q1.5a" + a, smooth)],
           "256x256", [], mesh_tf(-1.2, 1.2)) for a in (["0.01", "0.001"] if quick else ["0.01", "0.003", "0.001", "0.0003", "0.0001"])]
fin_tf = None
for stride in (4, 2, 1):
    probe = render(fin + ["--stride", str(stride)], "{0 1 1 1 0} {1 1 1 1 0}", "16x8", [], ["--rotate", "0,1,0", "0,0:1"])
    fin_tf = fin_tf or mesh_tf(*probe["mesh"]["scalar_range"])  # the stride-1 range's ends are at every stride
    meshes.append(("blunt fin, stride %d" % stride, fin + ["--stride", str(stride)], "527x200", ["--zoom", "2.8"], fin_tf))

times = {}
docs = {}
print("bench scaling: %d rounds, load %s" % (rounds, open("/proc/loadavg").read().split()[0]), flush=True)
for r in range(rounds):
    for v in volumes:
        doc = render([v], blobs_tf, "512x512", [], ["--rotate", "0.3,1,0.1", "0,360:4"])
        times.setdefault(v, []).extend(f["wall_seconds"] for f in doc["frames"])
        docs[v] = doc
    for name, dataset, size, extra, tf in meshes:
        doc = render(dataset, tf, size, extra, ["--rotate", "0,1,0", "0,0:3"])
        times.setdefault(name, []).extend(f["wall_seconds"] for f in doc["frames"])
        docs[name] = doc
    print("  round %d done" % (r + 1), flush=True)

regular_rows = []
for v in volumes:
    doc, ms = docs[v], statistics.median(times[v]) * 1e3
    samples = statistics.median(f["samples"] for f in doc["frames"])
    dims = doc["dims"]
    regular_rows.append({"dataset": v, "voxels": dims[0] * dims[1] * dims[2], "frame_ms": round(ms, 2),
                         "samples_per_frame": int(samples), "ns_per_sample": round(ms * 1e6 / samples, 3),
                         "rays_per_frame": int(statistics.median(f["rays"] for f in doc["frames"])),
                         "full_supervoxels": doc["frames"][0].get("full_supervoxels", "")})
sweep_rows = []
for name, *_ in meshes:
    doc, ms = docs[name], statistics.median(times[name]) * 1e3
    f0 = doc["frames"][0]
    sweep_rows.append({"mesh": name, "tetrahedra": doc["mesh"]["tetrahedra"], "image": "x".join(map(str, doc["image"])),
                       "frame_ms": round(ms, 2), "stretches": f0["intervals"], "ns_per_stretch": round(ms * 1e6 / f0["intervals"], 1),
                       "face_slices": f0["segments"], "events": f0["events"], "activations": f0.get("activations", ""),
                       "ns_per_stretch_slice_and_event": round(ms * 1e6 / (f0["intervals"] + f0["segments"] + f0["events"]), 1),
                       "bytes_per_tet": round(doc["memory_bytes"]["bytes_per_tet"], 1),
                       "working_bytes": f0.get("working_bytes", ""),
                       "working_bytes_per_thread": f0.get("working_bytes_per_thread", "")})
write_csv(out, "scaling_regular.csv", regular_rows)
write_csv(out, "scaling_sweep.csv", sweep_rows)
for row in regular_rows + sweep_rows:
    print("  " + ", ".join("%s %s" % kv for kv in row.items()))

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    panels = [(regular_rows, "samples_per_frame", "ns_per_sample", lambda r: r["dataset"].replace("gen:blobs:", ""), "o-",
               "samples per frame (millions)", "ns per sample (frame time / samples)", "regular caster, gen:blobs, 512x512"),
              (sweep_rows, "stretches", "ns_per_stretch", lambda r: r["mesh"].replace("volume bound ", ""), "s",
               "stretches of rays integrated per frame (millions)", "ns per stretch (frame time / stretches)",
               "sweep-plane caster")]
    for ax, (table, x, y, label, style, xlabel, ylabel, title) in zip(axes, panels):
        ax.plot([r[x] / 1e6 for r in table], [r[y] for r in table], style)
        for r in table:
            ax.annotate(label(r), (r[x] / 1e6, r[y]), fontsize=7)
        ax.set(xlabel=xlabel, ylabel=ylabel, title=title)
        ax.set_ylim(bottom=0)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "scaling.png"), dpi=100)
except ImportError:
    print("bench: matplotlib missing, no plot", file=sys.stderr)
