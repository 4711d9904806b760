#!/usr/bin/env python3
"""Reading VTK XML files: pvr's readers against VTK 9.7.1's own, side by side.

Usage: bench_vtk_xml.py PVR_LOAD_BENCH VTK_PYTHON OUT_DIR [--quick]

VTK (in VTK_PYTHON's environment, from PyPI) writes the datasets once: a
vtkRTAnalyticSource image (Float32, 256^3; 96^3 with --quick) as legacy VTK,
.vti appended raw, appended zlib, inline base64, and a .pvti of 8 zlib pieces;
its tetrahedra (vtkDataSetTriangleFilter, 48^3 / 24^3 points) as legacy VTK,
.vtu zlib and a .pvtu of 4 zlib pieces. Then, in each of 5 rounds (3 with
--quick), every file is read by pvr (pvr-load-bench: the file to a Volume or
finished TetMesh, with its topology) and by VTK's reader (Update() in a fresh
process), one after the other. Writes OUT_DIR/vtk_xml_load.csv: medians, the
ratio VTK / pvr, file bytes and pvr's bytes held per voxel or per tetrahedron.
"""
import csv
import os
import statistics
import subprocess
import sys
import tempfile

MAKE = r'''
import sys, vtk
n, m, d = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
src = vtk.vtkRTAnalyticSource(); src.SetWholeExtent(0, n - 1, 0, n - 1, 0, n - 1); src.Update()
img = src.GetOutput()
def image(name, mode, zlib=False):
    w = vtk.vtkXMLImageDataWriter(); w.SetFileName(d + "/" + name); w.SetInputData(img)
    {"binary": w.SetDataModeToBinary, "appended": w.SetDataModeToAppended}[mode]()
    w.SetEncodeAppendedData(0)  # raw bytes after the '_'
    w.SetCompressorTypeToZLib() if zlib else w.SetCompressorTypeToNone()
    assert w.Write() == 1
image("image_raw.vti", "appended"); image("image_zlib.vti", "appended", True); image("image_base64.vti", "binary")
w = vtk.vtkStructuredPointsWriter(); w.SetFileName(d + "/image.vtk"); w.SetInputData(img); w.SetFileTypeToBinary(); assert w.Write() == 1
p = vtk.vtkXMLPImageDataWriter(); p.SetFileName(d + "/image8.pvti"); p.SetInputConnection(src.GetOutputPort())
p.SetNumberOfPieces(8); p.SetStartPiece(0); p.SetEndPiece(7); p.SetDataModeToAppended(); p.SetEncodeAppendedData(0)
p.SetCompressorTypeToZLib(); assert p.Write() == 1
s2 = vtk.vtkRTAnalyticSource(); s2.SetWholeExtent(0, m - 1, 0, m - 1, 0, m - 1)
tets = vtk.vtkDataSetTriangleFilter(); tets.SetInputConnection(s2.GetOutputPort()); tets.Update()
ug = tets.GetOutput()
w = vtk.vtkUnstructuredGridWriter(); w.SetFileName(d + "/mesh.vtk"); w.SetInputData(ug); w.SetFileTypeToBinary(); assert w.Write() == 1
w = vtk.vtkXMLUnstructuredGridWriter(); w.SetFileName(d + "/mesh_zlib.vtu"); w.SetInputData(ug); w.SetEncodeAppendedData(0)
w.SetCompressorTypeToZLib(); assert w.Write() == 1
piece = vtk.vtkExtractUnstructuredGridPiece(); piece.SetInputData(ug)
p = vtk.vtkXMLPUnstructuredGridWriter(); p.SetFileName(d + "/mesh4.pvtu"); p.SetInputConnection(piece.GetOutputPort())
p.SetNumberOfPieces(4); p.SetStartPiece(0); p.SetEndPiece(3); p.SetEncodeAppendedData(0); p.SetCompressorTypeToZLib()
assert p.Write() == 1
print(n ** 3, ug.GetNumberOfCells())  # the source's output is the last piece now: count from n
'''

READ = r'''
import sys, time, vtk
f = sys.argv[1]
ext = f.rsplit(".", 1)[1]
r = {"vti": vtk.vtkXMLImageDataReader, "pvti": vtk.vtkXMLPImageDataReader, "vtu": vtk.vtkXMLUnstructuredGridReader,
     "pvtu": vtk.vtkXMLPUnstructuredGridReader}.get(ext)
if r is None:
    r = vtk.vtkUnstructuredGridReader if "mesh" in f else vtk.vtkStructuredPointsReader
r = r(); r.SetFileName(f)
t = time.perf_counter(); r.Update(); print(time.perf_counter() - t)
'''


def file_bytes(path):
    total = os.path.getsize(path)
    base = os.path.splitext(path)[0]
    if path.endswith((".pvti", ".pvtu")):
        d = os.path.dirname(path)
        for name in os.listdir(d):
            if name.startswith(os.path.basename(base) + "_"):
                total += os.path.getsize(os.path.join(d, name))
    return total


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    quick = "--quick" in sys.argv
    load_bench, vtk_python, out_dir = args[:3]
    n, m, rounds = (96, 24, 3) if quick else (256, 48, 5)
    work = tempfile.mkdtemp(prefix="pvr-bench-vtk-xml-")
    points, cells = subprocess.run([vtk_python, "-c", MAKE, str(n), str(m), work], check=True, capture_output=True,
                                   text=True).stdout.split()
    names = ["image.vtk", "image_raw.vti", "image_zlib.vti", "image_base64.vti", "image8.pvti", "mesh.vtk", "mesh_zlib.vtu",
             "mesh4.pvtu"]
    files = [os.path.join(work, f) for f in names]
    ours = {f: [] for f in files}
    theirs = {f: [] for f in files}
    held = {}
    for r in range(rounds):
        for f in files:
            out = subprocess.run([load_bench, f, "--rounds", "1"], check=True, capture_output=True, text=True).stdout
            row = out.strip().splitlines()[-1].split(",")
            ours[f].append(float(row[2]))
            held[f] = int(row[3])
            theirs[f].append(float(subprocess.run([vtk_python, "-c", READ, f], check=True, capture_output=True,
                                                  text=True).stdout))
        print(f"round {r + 1}/{rounds} done", file=sys.stderr)
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "vtk_xml_load.csv"), "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(["file", "elements", "file_bytes", "pvr_median_s", "vtk_median_s", "vtk_over_pvr", "pvr_bytes_per_element"])
        for f, name in zip(files, names):
            count = int(points) if name.startswith("image") else int(cells)
            po, th = statistics.median(ours[f]), statistics.median(theirs[f])
            w.writerow([name, count, file_bytes(f), f"{po:.3f}", f"{th:.3f}", f"{th / po:.2f}", f"{held[f] / count:.1f}"])
            print(f"{name:18s} pvr {po:6.3f} s  vtk {th:6.3f} s  vtk/pvr {th / po:5.2f}")
    subprocess.run(["rm", "-rf", work])


if __name__ == "__main__":
    main()
