"""Meshes the benchmarks generate with TetGen (scripts/bench_irregular.py,
scripts/bench_scaling.py): a torus refined by a volume bound, boxes."""
import math
import os
import subprocess


def tetgen(work, name, points, facets, switches, scalar):
    """TetGen's quality mesh of a piecewise-linear complex, as a .node/.ele pair whose
    vertices carry scalar(x, y, z); returns the .node path."""
    poly = os.path.join(work, name + ".poly")
    with open(poly, "w") as f:
        f.write("%d 3 0 0\n" % len(points))
        for i, p in enumerate(points):
            f.write("%d %r %r %r\n" % (i, p[0], p[1], p[2]))
        f.write("%d 0\n" % len(facets))
        for fc in facets:
            f.write("1\n%d %s\n" % (len(fc), " ".join(map(str, fc))))
        f.write("0\n0\n")
    subprocess.run(["tetgen", "-p" + switches + "Q", poly], check=True, stdout=subprocess.DEVNULL)
    node = os.path.join(work, name + ".1.node")
    with open(node) as f:
        lines = f.read().split("\n")
    n = int(lines[0].split()[0])
    text = ["%d 3 1 0" % n]
    for line in lines[1:n + 1]:
        t = line.split()
        x, y, z = map(float, t[1:4])
        text.append("%s %r %r %r %r" % (t[0], x, y, z, scalar(x, y, z)))
    with open(node, "w") as f:
        f.write("\n".join(text) + "\n")
    return node


def torus_surface(nu=48, nv=16):
    pts, facets = [], []
    for j in range(nv):
        for i in range(nu):
            a, b = 2 * math.pi * i / nu, 2 * math.pi * j / nv
            pts.append(((1 + 0.4 * math.cos(b)) * math.cos(a), (1 + 0.4 * math.cos(b)) * math.sin(a), 0.4 * math.sin(b)))
    idx = lambda i, j: (j % nv) * nu + (i % nu)
    for j in range(nv):
        for i in range(nu):
            facets += [[idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)], [idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)]]
    return pts, facets


def box(pts, facets, lo, hi):
    b = len(pts)
    for i in range(8):
        pts.append((hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]))
    c = [b + i for i in range(8)]
    facets += [[c[0], c[1], c[3], c[2]], [c[4], c[5], c[7], c[6]], [c[0], c[1], c[5], c[4]], [c[2], c[3], c[7], c[6]],
               [c[0], c[2], c[6], c[4]], [c[1], c[3], c[7], c[5]]]
