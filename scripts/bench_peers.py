#!/usr/bin/env python3
"""pvr against VTK 9.7.1, side by side (scripts/bench.sh peers).

usage: bench_peers.py PVR PVR_BENCH VTK_PYTHON DATA_DIR OUT_DIR [--quick]

Regular volumes (neghip, gen:blobs:512, 512x512): pvr's configurations and VTK's
vtkFixedPointVolumeRayCastMapper. Tetrahedral meshes (the Blunt Fin at 527x200
at VTK's default framing, zoom 1, and at the Figure 23 view, zoom 2.8; the
combustor at 400x300, zoom 1): pvr's sweep and VTK's Bunyk ray caster
(vtkUnstructuredGridVolumeRayCastMapper), projected tetrahedra and ZSweep. The
same transfer function, opacity unit, views and framing everywhere; VTK reads
the very voxels pvr reads (exported by pvr-bench --export) and the same PLOT3D
files, tetrahedralized as ParaView's Tetrahedralize does.

In each of the rounds every renderer renders every view in turn (pvr through
`pvr render`, VTK in a fresh process: its first render of each view, which
builds its structures, is timed apart). Times are medians over views and
rounds. Every image of the first view is compared with pvr's reference mode
(RMS and max over RGB, /255) and kept in OUT_DIR/peers/. Writes
OUT_DIR/peers.csv (every renderer) and OUT_DIR/peers_ratios.csv (VTK's time
over pvr's fastest configuration within the accuracy bound: 2/255 for
volumes, 1/255 for meshes)."""
import json
import os
import statistics
import subprocess
import sys
import tempfile

from bench_csv import write_csv

pvr, pvr_bench, vtk_python, data, out = sys.argv[1:6]
quick = "--quick" in sys.argv[6:]
rounds = 1 if quick else 3
here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
work = tempfile.mkdtemp(prefix="pvr-bench-peers-")
images = os.path.join(out, "peers")
os.makedirs(images, exist_ok=True)


def run(args, **kw):
    r = subprocess.run(args, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit("bench: " + " ".join(args) + " failed:\n" + r.stderr[-3000:])
    return r


def compare(a, b):
    words = run([pvr, "compare", a, b]).stdout.split()
    return float(words[words.index("rms") + 1]) * 255, float(words[words.index("max_abs") + 1]) * 255


def tf_points(spec):
    """Control points of a .tf file or an inline list."""
    if "{" in spec:
        return [[float(x) for x in p.strip("{} ").split()] for p in spec.split("}") if p.strip("{} ")]
    pts = []
    for line in open(spec):
        words = line.split("#")[0].split()
        if len(words) == 5:
            pts.append([float(w) for w in words])
    return pts


def mesh_tf(lo, hi):
    """scripts/bench_irregular.py's translucent transfer function over the scalar range."""
    at = lambda f: lo + (hi - lo) * f
    return "{%g 0.1 0.2 0.9 0.0} {%g 0.2 0.7 1.0 0.08} {%g 0.9 0.9 0.3 0.3} {%g 1 0.2 0.1 0.6} {%g 1 0.2 0.1 0.6}" % (
        at(0), at(0.1), at(0.25), at(1.0), at(1))


class Case:
    def __init__(self, name, kind, dataset, size, tf, view, peers, ours, bound, views=1, zoom=1.0):
        self.name, self.kind, self.dataset, self.size, self.tf = name, kind, dataset, size, tf
        self.view, self.peers, self.ours, self.bound, self.views, self.zoom = view, peers, ours, bound, views, zoom
        self.times = {}   # renderer -> frame seconds
        self.first = {}   # renderer -> first-render seconds (VTK)
        self.errors = {}  # renderer -> (rms, max) /255
        self.pngs = {}


volume_ours = [("pvr post, step 0.5 (default)", []), ("pvr post, step 1", ["--step", "1"]),
               ("pvr preintegrated, step 0.5", ["--classification", "preintegrated"]),
               ("pvr preintegrated, step 1", ["--classification", "preintegrated", "--step", "1"]),
               ("pvr preintegrated, step 1.5", ["--classification", "preintegrated", "--step", "1.5"]),
               ("pvr preintegrated, step 1.5, one ray at a time",
                ["--classification", "preintegrated", "--step", "1.5", "--ray-packets", "off"]),
               # Coarser steps: pre-integration's point is that a smooth volume needs no fine one;
               # the fastest within the case's bound is the one compared.
               ("pvr preintegrated, step 2", ["--classification", "preintegrated", "--step", "2"]),
               ("pvr preintegrated, step 3", ["--classification", "preintegrated", "--step", "3"])]
# Float volumes only: sampled from a 16-bit copy of the voxels (--voxels u16).
float_ours = [("pvr preintegrated, step 1.5, 16-bit copy",
               ["--classification", "preintegrated", "--step", "1.5", "--voxels", "u16"]),
              ("pvr preintegrated, step 3, 16-bit copy", ["--classification", "preintegrated", "--step", "3", "--voxels", "u16"])]
mesh_ours = [("pvr sweep, exact (default)", []), ("pvr sweep, midpoint", ["--integration", "midpoint"]),
             ("pvr sweep, preintegrated", ["--integration", "preintegrated"])]
fin = [os.path.join(data, "plot3d/bluntfinxyz.bin"), "--q", os.path.join(data, "plot3d/bluntfinq.bin")]
comb = [os.path.join(data, "plot3d/combxyz.bin"), "--q", os.path.join(data, "plot3d/combq.bin")]
blobs = "gen:blobs:%d" % (128 if quick else 512)
cases = [
    Case("neghip", "volume", [os.path.join(data, "volumes/neghip.slc")], "512x512", os.path.join(root, "data/tf/neghip.tf"),
         ["0.3,1,0.1", "0,360:4"], ["fixed-point"], volume_ours, 2.0, views=4),
    Case(blobs, "volume", [blobs], "512x512", os.path.join(root, "data/tf/blobs.tf"), ["0.3,1,0.1", "0,360:2"],
         ["fixed-point"], volume_ours[:1] + volume_ours[3:] + float_ours, 2.0, views=2),
    Case("blunt fin, zoom 1 (VTK's framing)", "mesh", fin, "527x200", None, ["0,1,0", "0,0:3"],
         ["bunyk", "projected-tetrahedra", "zsweep"], mesh_ours, 1.0),
    Case("blunt fin, zoom 2.8 (Figure 23)", "mesh", fin, "527x200", None, ["0,1,0", "0,0:3"],
         ["bunyk", "projected-tetrahedra", "zsweep"], mesh_ours, 1.0, zoom=2.8),
    Case("combustor, zoom 1", "mesh", comb, "400x300", None, ["0,1,0", "0,0:3"],
         ["bunyk", "projected-tetrahedra", "zsweep"], mesh_ours, 1.0),
]
if quick:
    cases = [cases[0], cases[2]]
    for c in cases:
        c.peers = c.peers[:1]


def slug(text):
    return "".join(ch if ch.isalnum() else "_" for ch in text).strip("_").lower()


def render_pvr(case, label, extra, frames_spec=None):
    stats = os.path.join(work, "stats.json")
    pattern = os.path.join(work, slug(case.name + label) + "_%d.png")
    view = ["--rotate", case.view[0], frames_spec or case.view[1]]
    zoom = ["--zoom", str(case.zoom)] if case.zoom != 1.0 else []
    run([pvr, "render"] + case.dataset + ["--tf", case.tf, "--size", case.size, "--quiet", "--stats", stats,
                                          "--out", pattern] + view + zoom + extra)
    with open(stats) as f:
        doc = json.load(f)
    return doc, pattern % 0


def vtk_case(case, mapper):
    w, h = (int(v) for v in case.size.split("x"))
    spec = {"mapper": mapper, "tf": tf_points(case.tf), "size": [w, h], "zoom": case.zoom,
            "axis": [float(v) for v in case.view[0].split(",")], "angles": case.angles,
            "repeats": 2, "budget_seconds": 2.0,
            "png": os.path.join(work, slug(case.name + mapper) + ".png"), "out": os.path.join(work, "vtk.json")}
    if case.kind == "volume":
        spec.update(kind="volume", raw=case.raw, type=case.layout["type"], dims=case.layout["dims"],
                    spacing=case.layout["spacing"], scalar_range=case.layout["range"],
                    unit_distance=min(case.layout["spacing"]), sample_distance=0.5 * min(case.layout["spacing"]),
                    centre=[0.5 * (n - 1) * s for n, s in zip(case.layout["dims"], case.layout["spacing"])],
                    radius=0.5 * sum(((n - 1) * s) ** 2 for n, s in zip(case.layout["dims"], case.layout["spacing"])) ** 0.5)
    else:
        spec.update(kind="mesh", xyz=case.dataset[0], q=case.dataset[2], scalar_range=case.range,
                    unit_distance=case.unit_length)
    path = os.path.join(work, "case.json")
    with open(path, "w") as f:
        json.dump(spec, f)
    run([vtk_python, os.path.join(here, "vtk_peer_render.py"), path], timeout=1800)
    with open(spec["out"]) as f:
        doc = json.load(f)
    return doc, spec["png"]


# Preparation: the reference of each case's first view, the data for VTK.
print("bench peers: %d rounds, load %s" % (rounds, open("/proc/loadavg").read().split()[0]), flush=True)
for case in cases:
    if case.tf is None:
        case.tf = "{0 1 1 1 0} {1 1 1 1 0}"  # until the mesh's range is known
    probe, _ = render_pvr(case, "probe", [], case.view[1].split(":")[0].split(",")[0] + "," +
                          case.view[1].split(":")[0].split(",")[0] + ":1")
    if case.kind == "volume":
        case.raw = os.path.join(work, slug(case.name) + ".raw")
        case.layout = json.loads(run([pvr_bench, "--export", case.dataset[0], "--to", case.raw]).stdout)
    else:
        case.range = probe["mesh"]["scalar_range"]
        case.unit_length = probe["settings"]["unit_length"]
        case.tf = mesh_tf(*case.range)
    doc, _ = render_pvr(case, "angles", [])
    case.angles = [f["angle_degrees"] for f in doc["frames"]]
    first = case.view[1].split(":")[0].split(",")[0]
    _, case.reference = render_pvr(case, "reference", ["--reference"], "%s,%s:1" % (first, first))
    print("  %s: reference ready" % case.name, flush=True)

for r in range(rounds):
    for case in cases:
        for label, extra in case.ours:
            doc, png = render_pvr(case, label, extra)
            case.times.setdefault(label, []).extend(f["wall_seconds"] for f in doc["frames"])
            if r == 0:
                case.errors[label] = compare(png, case.reference)
                case.pngs[label] = png
        for mapper in case.peers:
            if r > 0 and statistics.median(case.times["vtk " + mapper]) > 2.0:
                continue  # seconds a frame: timed in the first round only
            doc, png = vtk_case(case, mapper)
            label = "vtk " + mapper
            case.times.setdefault(label, []).extend(doc["frame_seconds"])
            case.first.setdefault(label, []).extend(doc["first_seconds"])
            if r == 0:
                case.errors[label] = compare(png, case.reference)
                case.pngs[label] = png
        print("  round %d: %s done" % (r + 1, case.name), flush=True)

rows, ratios = [], []
for case in cases:
    ms = {k: statistics.median(v) * 1e3 for k, v in case.times.items()}
    within = [k for k, _ in case.ours if case.errors[k][0] <= case.bound]
    best = min(within, key=lambda k: ms[k]) if within else None
    for label in list(dict(case.ours)) + ["vtk " + m for m in case.peers]:
        dest = os.path.join(images, slug(case.name) + "__" + slug(label) + ".png")
        os.replace(case.pngs[label], dest)
        rows.append({"case": case.name, "image": case.size, "renderer": label, "frame_ms": round(ms[label], 2),
                     "first_ms": round(statistics.median(case.first[label]) * 1e3, 1) if label in case.first else "",
                     "rms_255": round(case.errors[label][0], 3), "max_255": round(case.errors[label][1], 1),
                     "frames": len(case.times[label]), "image_file": os.path.relpath(dest, out)})
    for mapper in case.peers:
        label = "vtk " + mapper
        for ours in [k for k, _ in case.ours]:
            ratios.append({"case": case.name, "vtk": mapper, "pvr": ours, "vtk_ms": round(ms[label], 2),
                           "pvr_ms": round(ms[ours], 2), "vtk_over_pvr": round(ms[label] / ms[ours], 2),
                           "pvr_rms_255": round(case.errors[ours][0], 3), "vtk_rms_255": round(case.errors[label][0], 3),
                           "pvr_within_bound": case.errors[ours][0] <= case.bound, "fastest_within_bound": ours == best})

write_csv(out, "peers.csv", rows)
write_csv(out, "peers_ratios.csv", ratios)
for row in ratios:
    if row["fastest_within_bound"]:
        print("%-36s %-22s %-30s vtk %8.1f ms  pvr %7.1f ms  ratio %5.2f  rms pvr %.2f vtk %.2f" % (
            row["case"], row["vtk"], row["pvr"], row["vtk_ms"], row["pvr_ms"], row["vtk_over_pvr"], row["pvr_rms_255"],
            row["vtk_rms_255"]))
