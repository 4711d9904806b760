#!/usr/bin/env python3
"""The dissertation's Table 1 on our data: for each DEM and epsilon, weak and
strong Greedy-Cuts, the greedy-insertion baseline (`pvr tin --method
insertion`) and pydelatin: time (median of repeats), triangles, working memory
and peak RSS beyond the input, max/RMS error and smallest angles from the
checker. Writes docs/bench/tin.csv and tin_triangles.png, tin_time.png.

usage: bench_tin.py PVR TERRAIN_DIR OUT_DIR VENV_PYTHON [--quick]"""
import csv, json, os, statistics, subprocess, sys, tempfile

pvr, terrain, out, venv_python = sys.argv[1:5]
quick = "--quick" in sys.argv[5:]
repeats = 1 if quick else 3

# Each entry: name, DEM, epsilons, and optionally a --window (Table 1 used 120x120 pieces).
dems = [
    ("bijou 120x67 window", os.path.join(terrain, "landlab_west_bijou_escarpment_129x67.asc"), [1], "0,0,120,67"),
    ("boulder 120x120 window", os.path.join(terrain, "landlab_SRTMGL3_boulder_240x144.asc"), [5], "60,12,120,120"),
    ("st-helens 120x120 window", os.path.join(terrain, "SainteHelens.dem"), [5], "100,170,120,120"),
    ("bijou 129x67", os.path.join(terrain, "landlab_west_bijou_escarpment_129x67.asc"), [1, 5]),
    ("pre-runout 80x122", os.path.join(terrain, "landlab_pre_runout_DEM_80x122.asc"), [0.5, 2]),
    ("boulder 240x144", os.path.join(terrain, "landlab_SRTMGL3_boulder_240x144.asc"), [5, 20]),
    ("st-helens USGS DEM with NODATA mask", os.path.join(terrain, "SainteHelens.dem"), [5, 20]),
    ("fractal 1000x1000", "gen:fractal:1000x1000:1", [5, 20]),
    ("islands 1000x1000 (NODATA)", "gen:islands:1000x1000:1", [5]),
]
if quick:
    dems = dems[3:6]

methods = [("greedy-cuts weak", ["--method", "greedy-cuts", "--feasibility", "weak"]),
           ("greedy-cuts weak, one pass", ["--method", "greedy-cuts", "--feasibility", "weak", "--one-pass"]),
           ("greedy-cuts weak, one pass, reach 1 (dissertation)",
            ["--method", "greedy-cuts", "--feasibility", "weak", "--one-pass", "--bite-reach", "1"]),
           ("greedy-cuts strong", ["--method", "greedy-cuts", "--feasibility", "strong"]),
           ("greedy-cuts strong, one pass", ["--method", "greedy-cuts", "--feasibility", "strong", "--allow-fallbacks"]),
           ("insertion (CGAL Delaunay)", ["--method", "insertion"])]

have_delatin = os.path.exists(venv_python) and subprocess.run(
    [venv_python, "-c", "import pydelatin"], capture_output=True).returncode == 0

DELATIN = r'''
import sys, time, json, numpy as np
from pydelatin import Delatin
path, eps = sys.argv[1], float(sys.argv[2])
with open(path) as f:
    header = {}
    for _ in range(6):
        k, v = f.readline().split()
        header[k.lower()] = float(v)
z = np.loadtxt(path, skiprows=6)
if "nodata_value" in header and (z == header["nodata_value"]).any():
    print(json.dumps({"skip": "NODATA"})); sys.exit()
h, w = z.shape
times = []
for _ in range(int(sys.argv[3])):
    t = time.perf_counter()
    tin = Delatin(z, width=w, height=h, max_error=eps)
    times.append(time.perf_counter() - t)
print(json.dumps({"triangles": int(len(tin.triangles)), "seconds": sorted(times)[len(times) // 2],
                  "max_error": float(tin.error)}))
'''

rows = []
with tempfile.TemporaryDirectory() as work:
    for name, dem, epsilons, *window in dems:
        for eps in epsilons:
            for method, base_args in methods:
                args = base_args + (["--window", window[0]] if window else [])
                times = []
                for r in range(repeats):  # memory and time without the checker's copy of the triangles
                    subprocess.run([pvr, "tin", dem, "--epsilon", str(eps), *args, "--stats", f"{work}/m.json",
                                    "--no-check", "--quiet"], check=True)
                    m = json.load(open(f"{work}/m.json"))
                    times.append(m["seconds"])
                subprocess.run([pvr, "tin", dem, "--epsilon", str(eps), *args, "--stats", f"{work}/c.json", "--quiet"],
                               check=True)
                c = json.load(open(f"{work}/c.json"))
                hist = c["check"]["min_angle_histogram_5deg"]
                total = max(1, sum(hist))
                rows.append({
                    "dem": name, "grid": "x".join(map(str, c["grid"])), "epsilon": eps, "method": method,
                    "seconds": round(statistics.median(times), 4), "triangles": c["triangles"],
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
            if have_delatin and dem.endswith(".asc") and not window:
                p = subprocess.run([venv_python, "-c", DELATIN, dem, str(eps), str(repeats)], capture_output=True, text=True,
                                   check=True)
                d = json.loads(p.stdout)
                if "skip" not in d:
                    rows.append({"dem": name, "grid": "", "epsilon": eps, "method": "pydelatin (hmm)",
                                 "seconds": round(d["seconds"], 4), "triangles": d["triangles"],
                                 "max_error": round(d["max_error"], 4)})
                    print(rows[-1], flush=True)

os.makedirs(out, exist_ok=True)
fields = ["dem", "grid", "epsilon", "method", "seconds", "triangles", "working_bytes", "peak_rss_beyond_input_bytes",
          "input_bytes", "max_error", "rms_error", "max_error_surface", "exact_cover", "fallbacks", "min_angle",
          "under_5deg_pct", "under_15deg_pct"]
with open(os.path.join(out, "tin.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=fields)
    w.writeheader()
    for r in rows:
        w.writerow(r)

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
cases = sorted({(r["dem"], r["epsilon"]) for r in rows}, key=lambda c: ([x[0] for x in dems].index(c[0]), float(c[1])))
names = [m for m, _ in methods] + (["pydelatin (hmm)"] if have_delatin else [])
for metric, fname, label in [("triangles", "tin_triangles.png", "triangles"), ("seconds", "tin_time.png", "seconds")]:
    fig, ax = plt.subplots(figsize=(11, 4.5))
    width = 0.8 / len(names)
    for i, m in enumerate(names):
        ys = [next((r[metric] for r in rows if (r["dem"], r["epsilon"]) == c and r["method"] == m), 0) for c in cases]
        ax.bar([k + i * width for k in range(len(cases))], ys, width, label=m)
    ax.set_xticks([k + 0.4 - width / 2 for k in range(len(cases))])
    ax.set_xticklabels([f"{d}\neps {e}" for d, e in cases], fontsize=7)
    ax.set_yscale("log")
    ax.set_ylabel(label)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, fname), dpi=110)
print("wrote", os.path.join(out, "tin.csv"))
