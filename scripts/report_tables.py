#!/usr/bin/env python3
"""Prints the tables of docs/performance.md from one `scripts/bench.sh all` run's CSV files.

usage: scripts/report_tables.py [docs/bench]

Each table is printed under a heading naming its section, in the report's own layout, so that
the report quotes the run's figures as they were written, not copied by hand. The prose around
them is the author's; this script only keeps the numbers and the files in step.
"""
import csv
import os
import statistics
import sys

bench = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "docs", "bench")


def rows(name):
    path = os.path.join(bench, name)
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def table(header, body):
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for r in body:
        print("| " + " | ".join(str(c) for c in r) + " |")
    print()


def f(v, digits=1):
    try:
        return ("%%.%df" % digits) % float(v)
    except (TypeError, ValueError):
        return v


def thousands(v):
    return "{:,}".format(int(float(v)))


def section(title):
    print("### " + title + "\n")


# Against VTK: the regular volumes, then the meshes.
section("Against VTK: regular volumes")
peers = rows("peers.csv")
ratios = rows("peers_ratios.csv")
volume_cases = [c for c in dict.fromkeys(r["case"] for r in peers) if not c.startswith(("blunt", "combustor"))]
body = []
for case in volume_cases:
    vtk = next(r for r in peers if r["case"] == case and r["renderer"].startswith("vtk"))
    best = next((r["pvr"] for r in ratios if r["case"] == case and r["fastest_within_bound"] == "True"), None)
    for i, r in enumerate(r for r in peers if r["case"] == case and not r["renderer"].startswith("vtk")):
        ratio = next(x for x in ratios if x["case"] == case and x["pvr"] == r["renderer"])
        shown = f(ratio["vtk_over_pvr"], 2) if ratio["pvr_within_bound"] == "True" else "(%s: over the bound)" % f(ratio["vtk_over_pvr"], 2)
        label = r["renderer"].replace("preintegrated", "pre-integrated")
        cells = [label, f(r["frame_ms"]), f(r["rms_255"], 2), f(r["max_255"], 0), shown]
        if r["renderer"] == best:
            cells = ["**%s**" % c for c in cells]
        body.append([case if i == 0 else ""] + cells)
    body.append(["", "VTK fixed-point", "%s (first %s)" % (f(vtk["frame_ms"]), f(vtk["first_ms"], 0)), f(vtk["rms_255"], 2),
                 f(vtk["max_255"], 0), ""])
table(["case", "renderer", "ms a frame", "RMS /255", "max /255", "VTK / this"], body)

section("Against VTK: meshes")
mesh_cases = [c for c in dict.fromkeys(r["case"] for r in peers) if c.startswith(("blunt", "combustor"))]
body = []
for case in mesh_cases:
    got = {r["renderer"]: r for r in peers if r["case"] == case}

    def cell(label):
        r = got.get(label)
        if not r:
            return "—"
        ms = float(r["frame_ms"])
        return ("%.1f s, %s" % (ms / 1e3, f(r["rms_255"], 2))) if ms > 2000 else ("%s ms, %s" % (f(ms), f(r["rms_255"], 2)))

    best = next((r for r in ratios if r["case"] == case and r["vtk"] == "bunyk" and r["fastest_within_bound"] == "True"), None)
    body.append([case, cell("pvr sweep, exact (default)"), cell("pvr sweep, midpoint"), cell("pvr sweep, preintegrated"),
                 cell("vtk bunyk"), cell("vtk projected-tetrahedra"), cell("vtk zsweep"),
                 "%s (%s)" % (f(best["vtk_over_pvr"], 2), best["pvr"].replace("pvr sweep, ", "")) if best else "—"])
table(["case", "pvr exact (default)", "pvr midpoint", "pvr pre-integrated", "VTK Bunyk", "VTK projected tetrahedra",
       "VTK ZSweep", "Bunyk / fastest pvr within 1/255"], body)

section("Against VTK: every ratio")
body = [[r["case"], r["vtk"], r["pvr"], f(r["vtk_over_pvr"], 2)] for r in ratios if r["vtk"] in ("fixed-point", "bunyk")]
table(["case", "VTK mapper", "pvr", "VTK / pvr"], body)

section("PARC versus naive")
parc = rows("regular_parc_vs_naive.csv")
body = []
for r in parc:
    if r["mode"] != "parc":
        continue
    naive = next(x for x in parc if x["dataset"] == r["dataset"] and x["shading"] == r["shading"] and x["mode"] == "naive")
    first = r["shading"] == "none"
    body.append([r["dataset"] if first else "", "%.0f%%" % (100 * float(r["full_fraction"])) if first else "",
                 {"none": "light", "phong": "medium", "phong-sobel": "heavy"}[r["shading"]], f(r["median_ms"]),
                 f(naive["median_ms"]), f(r["speedup"], 2), f(float(naive["samples_per_frame"]) / float(r["samples_per_frame"]), 2),
                 "%.0f M" % (float(r["samples_per_s"]) / 1e6)])
table(["dataset", "full supervoxels", "shading", "PARC ms", "naive ms", "speedup", "samples naive/PARC", "PARC samples/s"], body)

section("Speed against accuracy (selected rows; every row in regular_tradeoff.csv)")
trade = rows("regular_tradeoff.csv")
wanted = [("0.25", "post", "exact", "0.995", "4"), ("0.25", "post", "taylor", "0.995", "4"),
          ("0.25", "preintegrated", "exact", "0.995", "4"), ("0.5", "post", "exact", "0.995", "4"),
          ("0.5", "post", "exact", "1", "4"), ("0.5", "post", "exact", "0.98", "4"), ("0.5", "post", "exact", "0.9", "4"),
          ("0.5", "post", "taylor", "0.995", "4"), ("0.5", "post", "exact", "0.995", "2"), ("0.5", "post", "exact", "0.995", "8"),
          ("0.5", "preintegrated", "exact", "0.995", "4"), ("1", "post", "exact", "0.995", "4"), ("1", "post", "taylor", "0.995", "4"),
          ("1", "preintegrated", "exact", "0.995", "4"), ("1.5", "post", "exact", "0.995", "4"),
          ("1.5", "preintegrated", "exact", "0.995", "4"), ("2", "post", "exact", "0.995", "4"), ("2", "post", "taylor", "0.995", "4"),
          ("2", "preintegrated", "exact", "0.995", "4")]
body = []
for key in wanted:
    r = next((r for r in trade if (f(r["step"], 4).rstrip("0").rstrip("."), r["classification"], r["exponential"],
                                    f(r["ert"], 4).rstrip("0").rstrip("."), r["supervoxel"]) == key), None)
    if r:
        body.append([key[0], key[1].replace("preintegrated", "pre-integrated"), key[2], key[3], key[4], f(r["median_ms"]), f(r["rms_255"], 2)])
table(["step", "classification", "exponential", "ERT", "k", "ms", "RMS (/255)"], body)
reference = next((r for r in trade if r["classification"] == "reference"), None)
if reference:
    print("reference: %s ms a frame\n" % f(reference["median_ms"]))
# The Pareto front of every mode against post-classification's alone.
points = [(float(r["rms_255"]), float(r["median_ms"]), r) for r in trade if r["classification"] != "reference"]
for bound in (0.25, 0.5, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0):
    every = [p for p in points if p[0] <= bound]
    post = [p for p in every if p[2]["classification"] == "post"]
    if every:
        a = min(every, key=lambda p: p[1])
        line = "at <= %.2f/255: fastest %s ms (%s, step %s, ERT %s, k %s, %.2f)" % (
            bound, f(a[1]), a[2]["classification"], a[2]["step"], a[2]["ert"], a[2]["supervoxel"], a[0])
        if post:
            b = min(post, key=lambda p: p[1])
            line += "; post alone %s ms (step %s, ERT %s, k %s, %.2f)" % (f(b[1]), b[2]["step"], b[2]["ert"], b[2]["supervoxel"], b[0])
        print("- " + line)
print()

section("Memory (regular)")
memory = rows("regular_memory.csv")
body = []
for name in dict.fromkeys(r["dataset"] for r in memory):
    got = {r["supervoxel"]: r for r in memory if r["dataset"] == name}
    body.append([name, next(iter(got.values()))["voxel_type"]] + [f(got[k]["bytes_per_voxel"], 3) if k in got else "—" for k in ("2", "4", "8", "16")])
table(["dataset", "stored as", "k = 2", "k = 4", "k = 8", "k = 16"], body)

section("Pipeline: balance")
balance = rows("pipeline_balance.csv")
body = []
for mode in dict.fromkeys(r["balance"] for r in balance):
    got = [r for r in balance if r["balance"] == mode]
    full = [int(r["full_supervoxels"]) for r in got]
    cpu = [float(r["median_render_cpu_ms"]) for r in got]
    ratio = max(cpu) / min(cpu)
    target = ("≤ 1.3: met" if ratio <= 1.3 else "≤ 1.3: not met") if mode == "content" else (
        "naive ≥ 2: reached" if ratio >= 2 else "naive ≥ 2: not reached")
    body.append([{"content": "content-based (default)", "naive": "naive (equal volume)"}.get(mode, mode),
                 "%d/%d = %.2f" % (max(full), min(full), max(full) / min(full)), "**%.3f**" % ratio, target])
table(["partition", "full supervoxels max/min", "render CPU slowest/fastest", "target"], body)

section("Pipeline: rotations")
body = [["%s, %s" % (r["config"], r["mode"]), r["ranks"], f(r["first_frame_s"], 2), f(r["steady_frame_s"], 3), f(r["slowest_renderer_s"], 3),
         f(r["steady_over_slowest"], 2), f(float(r["model_t_r_s"]) + float(r["model_m"]) * float(r["model_t_c_s"]), 3)]
        for r in rows("pipeline_rotation.csv")]
table(["configuration", "ranks", "first frame s", "steady frame s (median interval)", "slowest renderer s", "steady / slowest",
       "model t_r + m t_c s"], body)
for r in rows("pipeline_rotation.csv"):
    print("- %s %s: RLE ratio %s, cluster memory predicted %s, measured %s" % (r["config"], r["mode"], f(r["rle_ratio"], 1),
                                                                              r["cluster_memory_predicted"], r["cluster_memory_measured"]))
print()

section("Pipeline: compositing strategies")
body = [[r["dataset"], r["renderers"], r["strategy"], r["ranks"], f(r["steady_frame_ms"]), f(r["first_frame_ms"], 0 if float(r["first_frame_ms"]) > 200 else 1),
         f(r["composite_cpu_ms_per_frame"])] for r in rows("pipeline_compositing.csv")]
table(["dataset", "renderers", "strategy", "ranks", "frame interval ms", "first frame ms", "composite ms"], body)

section("Cost per unit of work: regular")
body = [[r["dataset"].replace("gen:blobs:", "").replace("128", "128³").replace("256", "256³").replace("512", "512³") if "x" not in r["dataset"] else r["dataset"].replace("gen:blobs:", ""), "%.1f M" % (int(r["voxels"]) / 1e6), f(r["frame_ms"]),
         "%.2f M" % (float(r["samples_per_frame"]) / 1e6), f(r["ns_per_sample"])] for r in rows("scaling_regular.csv")]
table(["volume", "voxels", "ms a frame", "samples a frame", "ns a sample"], body)

section("Cost per unit of work: sweep")
body = [[r["mesh"], thousands(r["tetrahedra"]), f(r["frame_ms"]), "%s k" % thousands(float(r["stretches"]) / 1e3),
         f(r["ns_per_stretch"], 0), "%s k" % thousands(float(r["face_slices"]) / 1e3), thousands(r["events"]),
         thousands(r.get("activations") or 0),
         f(r["bytes_per_tet"]), "%.2f MB" % (float(r["working_bytes_per_thread"]) / 1e6)] for r in rows("scaling_sweep.csv")]
table(["mesh", "tetrahedra", "ms a frame", "stretches", "ns a stretch", "face slices", "events", "activations", "bytes a tet",
       "working set a thread"], body)

section("Sessions")
body = []
for r in rows("session.csv"):
    if r["measure"] == "throughput":
        body.append(["%s animation, %s" % (r["image"], r["encoding"]), "%s, %s rank(s)" % (os.path.basename(r["dataset"]), r["nodes"]),
                     "%s frames/s, %s MB/s, RLE ratio %s" % (r["frames_per_second"], r["megabytes_per_second"], r["rle_ratio"])])
    else:
        body.append([r["measure"], "%s %s, %s rank(s)" % (r["dataset"], r["image"], r["nodes"]), "%.2f ms" % (float(r["median_seconds"]) * 1e3)])
table(["measure", "setting", "median"], body)
short = {"landlab_west_bijou_escarpment_129x67.asc": "bijou 129x67", "landlab_pre_runout_DEM_80x122.asc": "pre-runout 80x122",
         "landlab_SRTMGL3_boulder_240x144.asc": "boulder 240x144", "SainteHelens.dem": "St Helens",
         "gen:fractal:1000x1000:1": "fractal 1000x1000"}
body = [[short.get(r["dem"], r["dem"]), r["epsilon"], thousands(r["triangles"]), "%.1f ms" % (float(r["session_seconds"]) * 1e3),
         "%.1f ms" % (float(r["pvr_tin_seconds"]) * 1e3), f(r["session_over_pvr_tin"], 2)] for r in rows("session_tin.csv")]
table(["DEM", "eps", "triangles", "`:s tin`", "`pvr tin`", "ratio"], body)
interactive = rows("session_interactive.csv")
body = []
for n in dict.fromkeys(r["nodes"] for r in interactive):
    got = {r["measure"]: r["median_milliseconds"] for r in interactive if r["nodes"] == n}
    body.append([n, "%s ms" % got.get("drag_to_coarse_frame", "—"), "%s ms" % got.get("release_to_full_frame", "—")])
table(["ranks", "drag -> coarse frame", "release -> full frame"], body)

section("TINs")
keys = ["dem", "epsilon", "decimation_triangles", "pydelatin_triangles", "triangles_over_pydelatin", "decimation_seconds",
        "pydelatin_seconds", "seconds_over_pydelatin", "strong_triangles", "strong_over_weak", "greedy_cuts_triangles",
        "decimation_over_greedy_cuts", "working_over_input"]
body = [[r[k] if r[k] not in ("", "None") else "—" for k in keys] for r in rows("tin_vs_pydelatin.csv")]
table(["DEM", "eps", "decimation", "pydelatin", "ratio", "decimation s", "pydelatin s", "time ratio", "strong", "strong/weak",
       "GC weak (old default)", "decimation/GC", "working bytes / input"], body)
tv = rows("tin_vs_pydelatin.csv")
with_py = [r for r in tv if r["triangles_over_pydelatin"] not in ("", "None")]
if with_py:
    ratio = [float(r["triangles_over_pydelatin"]) for r in with_py]
    print("triangles / pydelatin: %.2f-%.2f, median %.2f over %d rows" % (min(ratio), max(ratio), statistics.median(ratio), len(ratio)))
    strong = [float(r["strong_over_weak"]) for r in tv if r["strong_over_weak"] not in ("", "None")]
    print("strong / weak <= 1.3 on %d of %d rows; range %.2f-%.2f\n" % (sum(s <= 1.3 for s in strong), len(strong), min(strong), max(strong)))

section("Tetrahedral meshes: knobs")
body = []
previous = None
for r in rows("irregular.csv"):
    body.append([r["scene"] if r["scene"] != previous else "", r["config"], f(r["ms_median"]), f(r["us_per_tet"], 2),
                 f(r["us_per_pixel"], 2), f(r["rms_255"], 2), f(r["max_255"], 0)])
    previous = r["scene"]
table(["scene", "configuration", "ms", "µs/tet", "µs/pixel", "RMS", "max"], body)
refs = [float(r["reference_ms"]) for r in rows("irregular.csv") if r.get("reference_ms")]
if refs:
    print("reference: %.1f-%.1f s\n" % (min(refs) / 1e3, max(refs) / 1e3))

section("Tetrahedral meshes: image size")
image = rows("irregular_image_size.csv")
one = [r for r in image if r["threads"] == "1"]
body = [["stretches integrated"] + ["%.2f M" % (float(r["intervals"]) / 1e6) for r in one]]
for threads in dict.fromkeys(r["threads"] for r in image):
    got = [r for r in image if r["threads"] == threads]
    body.append(["ms, %s thread%s" % (threads, "" if threads == "1" else "s")] + [f(r["ms_median"]) for r in got])
    body.append(["ms per 1,000 stretches, %s thread%s" % (threads, "" if threads == "1" else "s")] +
                [f(1e3 * float(r["ms_median"]) / float(r["intervals"]), 2) for r in got])
table(["Blunt Fin, Figure 23 view"] + [r["image"] for r in one], body)
sizes = rows("irregular_mesh_size.csv")
mesh = [r for r in sizes if r["slices"] == "sweep"]
table(["refined tori, 256x256, 1 thread"] + [thousands(r["tetrahedra"]) for r in mesh],
      [[kind + " ms"] + [f(r["ms_median"]) for r in sizes if r["slices"] == kind] for kind in dict.fromkeys(r["slices"] for r in sizes)] +
      [["events (sweep)"] + [thousands(r["events"]) for r in mesh]])

section("Tetrahedral meshes: lock-step")
lock = rows("irregular_lockstep.csv")
images = list(dict.fromkeys(r["image"] for r in lock))
table(["image"] + images, [[kind + " ms (events)"] + ["%s (%s)" % (f(r["ms_median"]), thousands(r["events"]))
                                                     for i in images for r in lock if r["image"] == i and r["slices"] == kind]
                           for kind in dict.fromkeys(r["slices"] for r in lock)])

section("Meshes through MPI: balance")
mpi = rows("irregular_mpi_balance.csv")
body = []
for mesh_name in dict.fromkeys(r["mesh"] for r in mpi):
    for view in ("one view", "rotation"):
        for n in ("4", "8"):
            got = {r["balance"]: r for r in mpi if r["mesh"] == mesh_name and r["view"] == view and r["renderers"] == n}
            if got:
                work = float(got["work"]["sweep_cpu_max_over_min"])
                body.append([{"bluntfin": "Blunt Fin"}.get(mesh_name, mesh_name), view, n, f(got["vertices"]["sweep_cpu_max_over_min"], 2),
                             "**%.2f**" % work, f(got["work"]["tets_max_over_min"], 2), "met" if work <= 1.3 else "not met"])
table(["mesh", "views", "N", "`--balance vertices`", "`--balance work`", "tetrahedra max/min (work)", "target ≤ 1.3"], body)
body = []
for mesh_name in dict.fromkeys(r["mesh"] for r in mpi):
    for n in ("4", "8"):
        got = [r for r in mpi if r["mesh"] == mesh_name and r["renderers"] == n]
        v = sorted(float(r["max_rank_over_whole_per_n"]) for r in got if r["balance"] == "vertices")
        w = sorted(float(r["max_rank_over_whole_per_n"]) for r in got if r["balance"] == "work")
        met = lambda balance: all(int(r["max_rank_bytes"]) <= int(r["memory_target_bytes"]) for r in got if r["balance"] == balance)
        verdict = "met" if met("vertices") and met("work") else "vertices met, work not" if met("vertices") else "not met"
        span = lambda x, d: ("%.*f" % (d, x[0])) if x[0] == x[-1] else "%.*f-%.*f" % (d, x[0], d, x[-1])
        body.append(["%s, %s" % ({"bluntfin": "Blunt Fin"}.get(mesh_name, mesh_name), n), span(v, 3), span(w, 2), verdict])
table(["mesh, N", "vertices: max rank / (whole / N)", "work: max rank / (whole / N)", "target ≤ 1.3 x whole / N + 1 MB"], body)
stencils = {}
for r in mpi:
    stencils.setdefault((r["mesh"], r["balance"]), []).append((float(r["stencils_per_covered_pixel"]),
                                                               float(r["stencil_bytes_per_frame"]) / float(r["rgba_subimage_bytes_per_frame"])))
for key, v in stencils.items():
    print("- %s, %s: stencils per covered pixel %.1f-%.1f, bytes against RGBA sub-images %.2f-%.2f" % (
        key[0], key[1], min(a for a, _ in v), max(a for a, _ in v), min(b for _, b in v), max(b for _, b in v)))
print()

section("Meshes through MPI: frames in flight")
pipe = rows("irregular_mpi_pipelining.csv")
body = []
for mesh_name in dict.fromkeys(r["mesh"] for r in pipe):
    for comp in dict.fromkeys(r["compositing"] for r in pipe if r["mesh"] == mesh_name):
        got = {r["frames_in_flight"]: r for r in pipe if r["mesh"] == mesh_name and r["compositing"] == comp}
        many, one = got[max(got, key=int)], got["1"]
        body.append([mesh_name, comp, "%s s" % f(many["steady_frame_seconds"], 3), "%s s" % f(one["steady_frame_seconds"], 3),
                     f(float(one["steady_frame_seconds"]) / float(many["steady_frame_seconds"]), 2), "%s s" % f(many["t_r_cpu_seconds"], 3),
                     "%s s" % f(many["stencil_merge_seconds"], 3),
                     "%s s" % f(many["tree_compositing_seconds"], 3) if float(many["tree_compositing_seconds"] or 0) > 0 else "—",
                     "%.1f%%" % (100 * float(many["compositing_share"])), "%s s" % f(many["model_frame_seconds_on_8_nodes"], 3)])
table(["mesh", "compositing", "4 frames in flight", "one at a time", "ratio", "t_r (CPU, slowest rank)", "stencil merge", "tree",
       "compositing share", "model on 8 nodes"], body)

section("Meshes through MPI: ParaView")
body = [[r["mesh"], r["ranks"], "%s s" % f(r["paraview_frame_seconds"], 3), "%s s" % f(r["pvr_frame_seconds"], 3), f(r["paraview_over_pvr"], 2),
         r["rounds"]] for r in rows("irregular_mpi_paraview.csv")]
table(["mesh", "ranks", "ParaView", "pvr", "ParaView / pvr", "rounds"], body)

section("VTK XML")
body = [[r["file"], "%.1f MB" % (int(r["file_bytes"]) / 1e6), "%s s" % r["pvr_median_s"], "%s s" % r["vtk_median_s"], r["vtk_over_pvr"]]
        for r in rows("vtk_xml_load.csv")]
table(["file", "bytes", "pvr", "VTK", "VTK / pvr"], body)
