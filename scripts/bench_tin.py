#!/usr/bin/env python3
"""TINs side by side (issue 16; the dissertation's Table 1 on our data): for
each DEM and epsilon, decimation (the default, weak and strong), Greedy-Cuts
(weak, one pass, the dissertation's reach, strong), the greedy-insertion
baseline and pydelatin (hmm, Garland-Heckbert greedy insertion) in interleaved
rounds, medians of the times. Our TINs are checked by `pvr tin`'s own checker;
pydelatin's by an independent numpy check here (every grid point, coverage).
pydelatin reads the very heights we simplify: `pvr tin --write-dem` writes each
DEM (window, generated terrain) as an ESRI grid for it. DEMs with NODATA are
left out for pydelatin (it has no mask).

Writes docs/bench/tin.csv (every row), tin_vs_pydelatin.csv (the ratios),
tin_triangles.png and tin_time.png.

usage: bench_tin.py PVR TERRAIN_DIR OUT_DIR VENV_PYTHON [--quick]"""
import csv, json, os, statistics, subprocess, sys, tempfile

pvr, terrain, out, venv_python = sys.argv[1:5]
quick = "--quick" in sys.argv[5:]
repeats = 1 if quick else 3
slow_seconds = 3.0  # a configuration slower than this is timed once

ALL = [0.5, 1, 2, 5, 10, 20]
# name, DEM, epsilons, window (Table 1 used 120x120 pieces), full method list?
dems = [
    ("bijou 120x67 window", os.path.join(terrain, "landlab_west_bijou_escarpment_129x67.asc"), [1], "0,0,120,67", True),
    ("boulder 120x120 window", os.path.join(terrain, "landlab_SRTMGL3_boulder_240x144.asc"), [5], "60,12,120,120", True),
    ("st-helens 120x120 window", os.path.join(terrain, "SainteHelens.dem"), [5], "100,170,120,120", True),
    ("bijou 129x67", os.path.join(terrain, "landlab_west_bijou_escarpment_129x67.asc"), ALL, None, False),
    ("pre-runout 80x122 (NODATA column)", os.path.join(terrain, "landlab_pre_runout_DEM_80x122.asc"), ALL, None, False),
    ("boulder 240x144", os.path.join(terrain, "landlab_SRTMGL3_boulder_240x144.asc"), ALL, None, False),
    ("st-helens USGS DEM (NODATA mask)", os.path.join(terrain, "SainteHelens.dem"), [1, 2, 5, 10, 20], None, False),
    ("fractal 1000x1000 seed 1", "gen:fractal:1000x1000:1", [2, 5, 20], None, False),
    ("fractal 1000x1000 seed 2", "gen:fractal:1000x1000:2", [2, 5, 20], None, False),
    ("ridge 1000x1000", "gen:ridge:1000x1000:1", [0.5], None, False),
    ("noise 200x200", "gen:noise:200x200:1", [2, 5], None, False),
    ("islands 1000x1000 (NODATA)", "gen:islands:1000x1000:1", [5], None, False),
]
if quick:
    dems = [dems[3], dems[5]]
    for d in dems:
        d[2][:] = [1, 5]

full_methods = [
    ("decimation (default)", []),
    ("decimation, strong", ["--feasibility", "strong"]),
    ("decimation from greedy-cuts", ["--start", "greedy-cuts"]),
    ("greedy-cuts weak", ["--method", "greedy-cuts"]),
    ("greedy-cuts weak, one pass", ["--method", "greedy-cuts", "--one-pass"]),
    ("greedy-cuts weak, one pass, reach 1 (dissertation)", ["--method", "greedy-cuts", "--one-pass", "--bite-reach", "1"]),
    ("greedy-cuts strong", ["--method", "greedy-cuts", "--feasibility", "strong"]),
    ("greedy-cuts strong, one pass", ["--method", "greedy-cuts", "--feasibility", "strong", "--allow-fallbacks"]),
    ("insertion (CGAL Delaunay)", ["--method", "insertion"]),
]
short = {"decimation (default)", "decimation, strong", "greedy-cuts weak", "greedy-cuts weak, one pass",
         "greedy-cuts strong", "insertion (CGAL Delaunay)"}
DELATIN_NAME = "pydelatin (hmm)"

have_delatin = os.path.exists(venv_python) and subprocess.run(
    [venv_python, "-c", "import pydelatin"], capture_output=True).returncode == 0
if not have_delatin:
    print("bench_tin: pydelatin is not installed; its rows are left out", file=sys.stderr)

# pydelatin on an ESRI grid: the time of Delatin() alone (as `seconds` is ours:
# no file reading); with --check, every valid grid point's error under its TIN
# and how many times each point is covered, by numpy, independently of pvr.
DELATIN = r'''
import sys, time, json, numpy as np
from pydelatin import Delatin
path, eps, check = sys.argv[1], float(sys.argv[2]), sys.argv[3] == "check"
header, skip = {}, 0
with open(path) as f:
    for line in f:
        k = line.split()
        try:
            float(k[0]); break
        except ValueError:
            header[k[0].lower()] = float(k[1]); skip += 1
z = np.loadtxt(path, skiprows=skip)
if (z == header.get("nodata_value", np.nan)).any():
    print(json.dumps({"skip": "NODATA"})); sys.exit()
h, w = z.shape
t = time.perf_counter()
tin = Delatin(z, width=w, height=h, max_error=eps)
seconds = time.perf_counter() - t
result = {"triangles": int(len(tin.triangles)), "vertices": int(len(tin.vertices)), "seconds": seconds,
          "reported_max_error": float(tin.error)}
if check:
    # pydelatin's y runs up from the last row: row = h - 1 - y.
    cols = tin.vertices[:, 0].astype(np.int64); rows = (h - 1 - tin.vertices[:, 1]).astype(np.int64)
    heights = z[rows, cols]
    err = np.zeros((h, w)); cover = np.zeros((h, w), np.int32)
    for a, b, c in tin.triangles:
        xs, ys = cols[[a, b, c]], rows[[a, b, c]]
        X, Y = np.meshgrid(np.arange(xs.min(), xs.max() + 1), np.arange(ys.min(), ys.max() + 1))
        d = float((xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]))
        if d == 0: continue
        l1 = ((X - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (Y - ys[0])) / d
        l2 = ((xs[1] - xs[0]) * (Y - ys[0]) - (X - xs[0]) * (ys[1] - ys[0])) / d
        l0 = 1 - l1 - l2
        m = (l0 >= -1e-12) & (l1 >= -1e-12) & (l2 >= -1e-12)
        zi = l0 * heights[a] + l1 * heights[b] + l2 * heights[c]
        np.maximum.at(err, (Y[m], X[m]), np.abs(zi[m] - z[Y[m], X[m]]))
        cover[Y[m], X[m]] += 1
    result.update({"max_error": float(err.max()), "rms_error": float(np.sqrt((err ** 2).mean())),
                   "uncovered": int((cover == 0).sum())})
print(json.dumps(result))
'''


def pvr_tin(dem, eps, args, stats, check):
    cmd = [pvr, "tin", dem, "--epsilon", str(eps), *args, "--stats", stats, "--quiet"] + ([] if check else ["--no-check"])
    subprocess.run(cmd, check=True)
    return json.load(open(stats))


def delatin(asc, eps, check):
    p = subprocess.run([venv_python, "-c", DELATIN, asc, str(eps), "check" if check else "time"], capture_output=True,
                       text=True, check=True)
    return json.loads(p.stdout)


rows = []
with tempfile.TemporaryDirectory() as work:
    for name, dem, epsilons, window, full in dems:
        methods = [m for m in full_methods if full or m[0] in short]
        win = ["--window", window] if window else []
        asc = f"{work}/dem.asc"
        info = pvr_tin(dem, 1e9, ["--method", "greedy-cuts", "--one-pass", "--write-dem", asc, *win], f"{work}/i.json", False)
        has_nodata = info["valid_samples"] != info["grid"][0] * info["grid"][1]
        for eps in epsilons:
            times = {m: [] for m, _ in methods}
            times[DELATIN_NAME] = []
            for r in range(repeats):  # interleaved rounds: each configuration once per round
                for method, args in methods:
                    if r > 0 and times[method][0] > slow_seconds:
                        continue
                    times[method].append(pvr_tin(dem, eps, args + win, f"{work}/m.json", False)["seconds"])
                    if r == 0:
                        memory = json.load(open(f"{work}/m.json"))
                        times[method + " memory"] = memory
                if have_delatin and not has_nodata:
                    times[DELATIN_NAME].append(delatin(asc, eps, False)["seconds"])
            for method, args in methods:
                c = pvr_tin(dem, eps, args + win, f"{work}/c.json", True)
                m = times[method + " memory"]
                hist = c["check"]["min_angle_histogram_5deg"]
                total = max(1, sum(hist))
                rows.append({
                    "dem": name, "grid": "x".join(map(str, c["grid"])), "epsilon": eps, "method": method,
                    "seconds": round(statistics.median(times[method]), 4), "triangles": c["triangles"],
                    "vertices": c["vertices"] if c["vertices"] else "",
                    "working_bytes": m["working_bytes"], "peak_rss_beyond_input_bytes": m["peak_rss_beyond_input_bytes"],
                    "input_bytes": m["input_bytes"],
                    "max_error": round(c["check"]["max_error"], 4), "rms_error": round(c["check"]["rms_error"], 4),
                    "max_error_surface": round(c["check"]["max_error_continuous"], 4),
                    "exact_cover": c["check"]["covers_exactly_once"],
                    "fallbacks": c.get("operations", {}).get("fallbacks", 0),
                    "min_angle": round(c["check"]["min_angle_degrees"], 2),
                    "under_5deg_pct": round(100 * hist[0] / total, 1),
                    "under_15deg_pct": round(100 * sum(hist[:3]) / total, 1),
                })
                print(rows[-1], flush=True)
            if times[DELATIN_NAME]:
                d = delatin(asc, eps, True)
                rows.append({"dem": name, "grid": "x".join(map(str, info["grid"])), "epsilon": eps,
                             "method": DELATIN_NAME, "seconds": round(statistics.median(times[DELATIN_NAME]), 4),
                             "triangles": d["triangles"], "vertices": d["vertices"],
                             "max_error": round(d["max_error"], 4), "rms_error": round(d["rms_error"], 4),
                             "exact_cover": d["uncovered"] == 0})
                print(rows[-1], flush=True)

os.makedirs(out, exist_ok=True)
fields = ["dem", "grid", "epsilon", "method", "seconds", "triangles", "vertices", "working_bytes",
          "peak_rss_beyond_input_bytes", "input_bytes", "max_error", "rms_error", "max_error_surface", "exact_cover",
          "fallbacks", "min_angle", "under_5deg_pct", "under_15deg_pct"]
with open(os.path.join(out, "tin.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=fields)
    w.writeheader()
    for r in rows:
        w.writerow(r)

# The ratios the issue asks for, one row per DEM and epsilon.
def find(dem, eps, method):
    return next((r for r in rows if r["dem"] == dem and r["epsilon"] == eps and r["method"] == method), None)

cases = []
for r in rows:
    if (r["dem"], r["epsilon"]) not in cases:
        cases.append((r["dem"], r["epsilon"]))
summary = []
for dem, eps in cases:
    dec, strong, hmm = find(dem, eps, "decimation (default)"), find(dem, eps, "decimation, strong"), find(dem, eps, DELATIN_NAME)
    old = find(dem, eps, "greedy-cuts weak")
    s = {"dem": dem, "epsilon": eps, "decimation_triangles": dec["triangles"], "decimation_seconds": dec["seconds"],
         "strong_triangles": strong["triangles"], "strong_over_weak": round(strong["triangles"] / dec["triangles"], 3),
         "greedy_cuts_triangles": old["triangles"], "decimation_over_greedy_cuts": round(dec["triangles"] / old["triangles"], 3),
         "decimation_bytes_per_triangle": round(dec["working_bytes"] / max(1, dec["triangles"]), 1),
         "working_over_input": round(dec["working_bytes"] / dec["input_bytes"], 3)}
    if hmm:
        s.update({"pydelatin_triangles": hmm["triangles"], "pydelatin_seconds": hmm["seconds"],
                  "pydelatin_max_error": hmm["max_error"],
                  "triangles_over_pydelatin": round(dec["triangles"] / hmm["triangles"], 3),
                  "seconds_over_pydelatin": round(dec["seconds"] / max(hmm["seconds"], 1e-6), 2)})
    summary.append(s)
summary_fields = ["dem", "epsilon", "decimation_triangles", "pydelatin_triangles", "triangles_over_pydelatin",
                  "decimation_seconds", "pydelatin_seconds", "seconds_over_pydelatin", "pydelatin_max_error",
                  "strong_triangles", "strong_over_weak", "greedy_cuts_triangles", "decimation_over_greedy_cuts",
                  "decimation_bytes_per_triangle", "working_over_input"]
with open(os.path.join(out, "tin_vs_pydelatin.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=summary_fields)
    w.writeheader()
    for s in summary:
        w.writerow(s)

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
names = ["decimation (default)", "decimation, strong", "greedy-cuts weak", "greedy-cuts strong",
         "insertion (CGAL Delaunay)"] + ([DELATIN_NAME] if have_delatin else [])
for metric, fname, label in [("triangles", "tin_triangles.png", "triangles"), ("seconds", "tin_time.png", "seconds")]:
    fig, ax = plt.subplots(figsize=(16, 5))
    width = 0.8 / len(names)
    for i, m in enumerate(names):
        ys = [(find(d, e, m) or {}).get(metric, 0) for d, e in cases]
        ax.bar([k + i * width for k in range(len(cases))], ys, width, label=m)
    ax.set_xticks([k + 0.4 - width / 2 for k in range(len(cases))])
    ax.set_xticklabels([f"{d}\neps {e}" for d, e in cases], fontsize=5, rotation=90)
    ax.set_yscale("log")
    ax.set_ylabel(label)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, fname), dpi=110)
print("wrote", os.path.join(out, "tin.csv"), "and tin_vs_pydelatin.csv")
