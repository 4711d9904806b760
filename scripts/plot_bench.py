#!/usr/bin/python3
"""Plots for the benchmark CSV files: plot_bench.py regular DIR."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def parc_vs_naive(directory):
    data = rows(f"{directory}/regular_parc_vs_naive.csv")
    datasets = sorted({r["dataset"] for r in data})
    shadings = ["none", "phong", "phong-sobel"]
    labels = {"none": "light (none)", "phong": "medium (Phong)", "phong-sobel": "heavy (Sobel Phong)"}
    fig, axes = plt.subplots(1, len(datasets), figsize=(6 * len(datasets), 4.5), squeeze=False)
    for ax, ds in zip(axes[0], datasets):
        for offset, mode in ((-0.2, "parc"), (0.2, "naive")):
            ms = [next(float(r["median_ms"]) for r in data if r["dataset"] == ds and r["shading"] == s and r["mode"] == mode)
                  for s in shadings]
            ax.bar([i + offset for i in range(len(shadings))], ms, width=0.4, label=mode.upper() if mode == "parc" else "naive")
        ax.set_xticks(range(len(shadings)), [labels[s] for s in shadings])
        dims = next(r["dims"] for r in data if r["dataset"] == ds)
        ax.set_title(f"{ds.split('/')[-1]} ({dims}) at 512x512")
        ax.set_ylabel("ms per frame (median)")
        ax.legend()
    fig.suptitle("PARC versus naive ray casting (cf. the dissertation's Figure 12)")
    fig.tight_layout()
    fig.savefig(f"{directory}/regular_parc_vs_naive.png", dpi=100)


def pareto(directory):
    data = [r for r in rows(f"{directory}/regular_tradeoff.csv") if r["exponential"] != "reference"]
    pts = [(float(r["median_ms"]), float(r["rms_255"]), r) for r in data]

    def front_of(points):
        front, best = [], float("inf")
        for ms, rms, r in sorted(points, key=lambda p: (p[0], p[1])):
            if rms < best:
                front.append((ms, rms, r))
                best = rms
        return front

    post_front = front_of([p for p in pts if p[2].get("classification", "post") == "post"])
    front = front_of(pts)
    fig, ax = plt.subplots(figsize=(8, 5.5))
    groups = (("post", "exact", "o", "post, exact exponential"), ("post", "taylor", "^", "post, taylor exponential"),
              ("preintegrated", "exact", "s", "pre-integrated"))
    for cls, exp, marker, label in groups:
        sel = [p for p in pts if p[2].get("classification", "post") == cls and p[2]["exponential"] == exp]
        ax.scatter([p[0] for p in sel], [p[1] for p in sel], marker=marker, alpha=0.5, label=label)
    ax.plot([p[0] for p in post_front], [p[1] for p in post_front], "b--", lw=1, label="front, post-classification only")
    ax.plot([p[0] for p in front], [p[1] for p in front], "k-", lw=1, label="front, every mode")
    for ms, rms, r in front:
        ax.annotate(f"{r.get('classification', 'post')[:3]} step {r['step']}, ert {r['ert']}, k {r['supervoxel']}", (ms, rms),
                    fontsize=7, xytext=(4, 4), textcoords="offset points")
    ax.axhline(2.0, color="r", ls=":", lw=1, label="2/255 target")
    ax.set_xlabel("ms per frame (median, neghip 512x512)")
    ax.set_ylabel("RMS error vs reference (x/255)")
    ax.set_yscale("log")
    ax.legend()
    ax.set_title("Speed/accuracy trade-off: step x classification x exponential x ERT x supervoxel")
    fig.tight_layout()
    fig.savefig(f"{directory}/regular_pareto.png", dpi=100)


def session(directory):
    data = [r for r in rows(os.path.join(directory, "session.csv")) if r["measure"] == "throughput"]
    labels = sorted({(r["dataset"].split("/")[-1], r["nodes"]) for r in data})
    fig, ax = plt.subplots(figsize=(6, 3.5))
    width = 0.38
    for k, encoding in enumerate(["rle", "raw"]):
        values = []
        for dataset, nodes in labels:
            match = [r for r in data if r["dataset"].split("/")[-1] == dataset and r["nodes"] == nodes and r["encoding"] == encoding]
            values.append(float(match[0]["megabytes_per_second"]) if match else 0)
        ax.bar([i + k * width for i in range(len(labels))], values, width, label=encoding)
    ax.set_xticks([i + width / 2 for i in range(len(labels))])
    ax.set_xticklabels([f"{d}\n{n} ranks" for d, n in labels])
    ax.set_ylabel("MB/s on the wire to pvrsh (512x512)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "session_throughput.png"), dpi=120)


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "session":
        session(sys.argv[2])
        print(f"plots in {sys.argv[2]}")
        return
    if len(sys.argv) != 3 or sys.argv[1] != "regular":
        sys.exit("usage: plot_bench.py regular DIR")
    parc_vs_naive(sys.argv[2])
    pareto(sys.argv[2])
    print(f"plots in {sys.argv[2]}")


if __name__ == "__main__":
    main()
