#!/usr/bin/env python3
"""Writes the time-series test files in this folder, each step with VTK's own
writers (run once, with VTK 9.7.1 from PyPI: python3 -m venv v &&
v/bin/pip install vtk==9.7.1 numpy && v/bin/python tests/data/time_series/make_series.py).
VTK has no .pvd writer (ParaView's vtkXMLPVDWriter is not in VTK's wheel), so
the collections are written here in the form ParaView writes them.

  blob_NNNN.vti   4 steps of a 16x14x12 image: a Gaussian blob advected along x,
                  "density" (Float32); blob.pvd (times 0, 0.5, 1, 1.5) and blob.series
  blob_parts.pvd  the same steps, each in two parts (z halves, a plane shared):
                  blob_parts_NNNN_P.vti, cut with vtkExtractVOI (one index space)
  wave_NNNN.vtu   4 steps of one tetrahedral mesh (vtkRTAnalyticSource, 9^3 points,
                  tetrahedralised) whose scalar "field" changes; wave.pvd
  wave_parts.pvd  those steps in two parts each (vtkExtractCells halves)
  remesh_NNNN.vtu 3 steps whose mesh changes at step 1 (a finer grid) and back;
                  remesh.pvd
"""
import json
import os

import numpy as np
import vtk
from vtk.util import numpy_support

here = os.path.dirname(os.path.abspath(__file__))
STEPS = 4


def path(name):
    return os.path.join(here, name)


def write_pvd(name, entries):
    """entries: (time, part, file) as ParaView's vtkXMLPVDWriter writes them."""
    lines = ['<?xml version="1.0"?>',
             '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian" header_type="UInt64">',
             '  <Collection>']
    for t, part, f in entries:
        lines.append('    <DataSet timestep="%s" group="" part="%d" file="%s"/>' % (repr(float(t)), part, f))
    lines += ['  </Collection>', '</VTKFile>', '']
    with open(path(name), 'w') as out:
        out.write('\n'.join(lines))


def blob_image(step):
    nx, ny, nz = 16, 14, 12
    img = vtk.vtkImageData()
    img.SetDimensions(nx, ny, nz)
    img.SetSpacing(1.0, 1.0, 1.25)
    img.SetOrigin(0.0, 0.0, 0.0)
    z, y, x = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    cx = 4.0 + 2.5 * step  # advected along x
    r2 = ((x - cx) / 3.5) ** 2 + ((y - 6.5) / 4.0) ** 2 + ((z - 5.5) / 3.0) ** 2
    density = (100.0 * np.exp(-2.0 * r2) + 2.0 * step).astype(np.float32).ravel()
    d = numpy_support.numpy_to_vtk(density, deep=True)
    d.SetName("density")
    img.GetPointData().SetScalars(d)
    return img


def write_image(img, name):
    w = vtk.vtkXMLImageDataWriter()
    w.SetInputData(img)
    w.SetFileName(path(name))
    w.SetDataModeToAppended()
    w.SetCompressorTypeToZLib()
    w.Write()


def wave_grid(step, n=9):
    src = vtk.vtkRTAnalyticSource()
    h = (n - 1) // 2
    src.SetWholeExtent(-h, h, -h, h, -h, h)
    src.SetMaximum(100.0 + 40.0 * step)
    src.SetStandardDeviation(0.4 + 0.1 * step)
    tets = vtk.vtkDataSetTriangleFilter()
    tets.SetInputConnection(src.GetOutputPort())
    tets.Update()
    grid = vtk.vtkUnstructuredGrid()
    grid.DeepCopy(tets.GetOutput())
    grid.GetPointData().GetScalars().SetName("field")
    return grid


def write_grid(grid, name):
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetInputData(grid)
    w.SetFileName(path(name))
    w.SetDataModeToAppended()
    w.Write()


def halves(grid):
    """Two parts: the cells whose first point lies below x = 0, and the others."""
    parts = []
    for below in (True, False):
        ids = vtk.vtkIdList()
        for c in range(grid.GetNumberOfCells()):
            p = grid.GetPoint(grid.GetCell(c).GetPointId(0))
            if (p[0] < 0) == below:
                ids.InsertNextId(c)
        ex = vtk.vtkExtractCells()
        ex.SetInputData(grid)
        ex.SetCellList(ids)
        ex.Update()
        part = vtk.vtkUnstructuredGrid()
        part.DeepCopy(ex.GetOutput())
        parts.append(part)
    return parts


def main():
    times = [0.5 * s for s in range(STEPS)]
    blob, blob_parts, wave, wave_parts = [], [], [], []
    for s in range(STEPS):
        img = blob_image(s)
        write_image(img, "blob_%04d.vti" % s)
        blob.append((times[s], 0, "blob_%04d.vti" % s))
        for p, (z0, z1) in enumerate(((0, 6), (6, 11))):
            voi = vtk.vtkExtractVOI()
            voi.SetInputData(img)
            voi.SetVOI(0, 15, 0, 13, z0, z1)
            voi.Update()
            name = "blob_parts_%04d_%d.vti" % (s, p)
            write_image(voi.GetOutput(), name)
            blob_parts.append((times[s], p, name))
        grid = wave_grid(s)
        write_grid(grid, "wave_%04d.vtu" % s)
        wave.append((times[s], 0, "wave_%04d.vtu" % s))
        for p, part in enumerate(halves(grid)):
            name = "wave_parts_%04d_%d.vtu" % (s, p)
            write_grid(part, name)
            wave_parts.append((times[s], p, name))
    write_pvd("blob.pvd", blob)
    write_pvd("blob_parts.pvd", blob_parts)
    write_pvd("wave.pvd", wave)
    write_pvd("wave_parts.pvd", wave_parts)
    with open(path("blob.series"), "w") as out:
        json.dump({"file-series-version": "1.0",
                   "files": [{"name": f, "time": t} for t, _, f in blob]}, out, indent=2)
        out.write("\n")
    remesh = []
    for s, n in enumerate((9, 11, 9)):
        write_grid(wave_grid(s, n), "remesh_%04d.vtu" % s)
        remesh.append((float(s), 0, "remesh_%04d.vtu" % s))
    write_pvd("remesh.pvd", remesh)


if __name__ == "__main__":
    main()
