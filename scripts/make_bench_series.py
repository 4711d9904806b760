"""Writes the time-series benchmark's data with VTK (run with the benchmarks'
venv python): `make_bench_series.py DIR STEPS N`.

  DIR/blobs/step_NNNN.vti  STEPS steps of an N^3 UInt8 image: four Gaussian blobs
                           advected along a circle (raw appended data, so reading
                           is the disk's and the parser's, not zlib's); blobs.pvd
  DIR/wave/step_NNNN.vtu   STEPS steps of one tetrahedral mesh (vtkRTAnalyticSource
                           on an (N/6 + 1)^3 grid, tetrahedralised) whose scalars change; wave.pvd
"""
import math
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

out, steps, n = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])


def pvd(path, files):
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">\n<Collection>\n')
        for i, name in enumerate(files):
            f.write('<DataSet timestep="%d" group="" part="0" file="%s"/>\n' % (i, name))
        f.write("</Collection>\n</VTKFile>\n")


def blobs():
    d = os.path.join(out, "blobs")
    os.makedirs(d, exist_ok=True)
    z, y, x = np.meshgrid(*(np.linspace(-1, 1, n, dtype=np.float32),) * 3, indexing="ij")
    names = []
    for s in range(steps):
        a = 2 * math.pi * s / steps
        v = np.zeros((n, n, n), np.float32)
        for k in range(4):
            b = a + k * math.pi / 2
            cx, cy, cz = 0.5 * math.cos(b), 0.5 * math.sin(b), 0.3 * math.sin(2 * b)
            v += np.exp(-((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) / 0.03)
        img = vtk.vtkImageData()
        img.SetDimensions(n, n, n)
        arr = numpy_support.numpy_to_vtk(np.clip(v * 200, 0, 255).astype(np.uint8).ravel(), deep=True)
        arr.SetName("density")
        img.GetPointData().SetScalars(arr)
        w = vtk.vtkXMLImageDataWriter()
        w.SetInputData(img)
        names.append("step_%04d.vti" % s)
        w.SetFileName(os.path.join(d, names[-1]))
        w.SetDataModeToAppended()
        w.EncodeAppendedDataOff()
        w.SetCompressorTypeToNone()
        w.Write()
    pvd(os.path.join(d, "blobs.pvd"), names)


def wave():
    d = os.path.join(out, "wave")
    os.makedirs(d, exist_ok=True)
    h = n // 12
    src = vtk.vtkRTAnalyticSource()
    src.SetWholeExtent(-h, h, -h, h, -h, h)
    tets = vtk.vtkDataSetTriangleFilter()
    tets.SetInputConnection(src.GetOutputPort())
    names = []
    for s in range(steps):
        src.SetMaximum(150 + 100 * math.sin(2 * math.pi * s / steps))
        src.SetXFreq(60 + 20 * math.cos(2 * math.pi * s / steps))
        tets.Update()
        w = vtk.vtkXMLUnstructuredGridWriter()
        w.SetInputData(tets.GetOutput())
        names.append("step_%04d.vtu" % s)
        w.SetFileName(os.path.join(d, names[-1]))
        w.SetDataModeToAppended()
        w.EncodeAppendedDataOff()
        w.SetCompressorTypeToNone()
        w.Write()
    pvd(os.path.join(d, "wave.pvd"), names)


blobs()
wave()
