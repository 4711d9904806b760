#!/usr/bin/env python3
"""Writes the VTK XML test files in this folder with VTK itself (run once, with
VTK 9.7.1 from PyPI: python3 -m venv v && v/bin/pip install vtk==9.7.1 &&
v/bin/python tests/data/vtk_xml/make_files.py). Each dataset is also written in
a legacy VTK file, the reference the readers' tests compare with.

  blob.*      a 12x10x8 image: "density" (Float32, the active scalars), "ramp"
              (UInt8) and "gradient" (3 components); spacing 1 1.5 2
  cells.*     an unstructured grid of voxels, hexahedra, wedges, pyramids and tetrahedra
  wavelet.*   tetrahedra of vtkRTAnalyticSource, whole and as a .pvtu of 3 pieces;
  wavelet4    vtkRTAnalyticSource's image as a .pvti of 4 pieces, and whole in legacy VTK
"""
import os

import vtk
from vtk.util import numpy_support
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))


def path(name):
    return os.path.join(here, name)


def blob_image():
    nx, ny, nz = 12, 10, 8
    img = vtk.vtkImageData()
    img.SetDimensions(nx, ny, nz)
    img.SetSpacing(1.0, 1.5, 2.0)
    img.SetOrigin(-3.0, 2.0, 0.5)
    z, y, x = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    r2 = ((x - 5.5) / 5.0) ** 2 + ((y - 4.5) / 4.0) ** 2 + ((z - 3.5) / 3.0) ** 2
    density = (100.0 * np.exp(-2.0 * r2) + 3.0 * x).astype(np.float32).ravel()
    ramp = ((x * 7 + y * 3 + z * 11) % 256).astype(np.uint8).ravel()
    grad = np.stack([x, y, z], axis=-1).reshape(-1, 3).astype(np.float64)
    d = numpy_support.numpy_to_vtk(density, deep=True)
    d.SetName("density")
    r = numpy_support.numpy_to_vtk(ramp, deep=True)
    r.SetName("ramp")
    g = numpy_support.numpy_to_vtk(grad, deep=True)
    g.SetName("gradient")
    img.GetPointData().AddArray(g)
    img.GetPointData().AddArray(r)
    img.GetPointData().SetScalars(d)
    return img


def write_xml(writer, data, name, mode, compressor=None, header64=False, big_endian=False, encode=False, block_size=None):
    w = writer()
    w.SetFileName(path(name))
    w.SetInputData(data)
    {"ascii": w.SetDataModeToAscii, "binary": w.SetDataModeToBinary, "appended": w.SetDataModeToAppended}[mode]()
    w.SetEncodeAppendedData(1 if encode else 0)
    if compressor is None:
        w.SetCompressorTypeToNone()
    else:
        w.SetCompressorTypeToZLib()
        if block_size:
            w.SetBlockSize(block_size)
    w.SetHeaderTypeToUInt64() if header64 else w.SetHeaderTypeToUInt32()
    if big_endian:
        w.SetByteOrderToBigEndian()
    assert w.Write() == 1, name


def write_vti(img, name, mode, **options):
    # Small zlib blocks: several of them, the last one short.
    write_xml(vtk.vtkXMLImageDataWriter, img, name, mode, block_size=512, **options)


def write_vtu(ug, name, mode, **options):
    write_xml(vtk.vtkXMLUnstructuredGridWriter, ug, name, mode, **options)


def legacy(data, name, writer):
    w = writer()
    w.SetFileName(path(name))
    w.SetInputData(data)
    w.SetFileTypeToBinary()
    assert w.Write() == 1, name


def cells_grid():
    # A 3x3x2 block of unit cells: each cell a different type (split as the legacy reader does).
    pts = vtk.vtkPoints()
    nx, ny, nz = 4, 4, 3
    ids = {}
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                ids[(i, j, k)] = pts.InsertNextPoint(i + 0.1 * j, j, k * 1.25)
    ug = vtk.vtkUnstructuredGrid()
    ug.SetPoints(pts)
    n = 0
    for k in range(nz - 1):
        for j in range(ny - 1):
            for i in range(nx - 1):
                c = [ids[(i + a, j + b, k + e)] for (a, b, e) in
                     [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]]
                kind = n % 4
                if kind == 0:
                    ug.InsertNextCell(vtk.VTK_HEXAHEDRON, 8, c)
                elif kind == 1:  # two wedges
                    ug.InsertNextCell(vtk.VTK_WEDGE, 6, [c[0], c[1], c[3], c[4], c[5], c[7]])
                    ug.InsertNextCell(vtk.VTK_WEDGE, 6, [c[1], c[2], c[3], c[5], c[6], c[7]])
                elif kind == 2:  # pyramid over the bottom face, and tetrahedra above it
                    centre = pts.InsertNextPoint(*[sum(pts.GetPoint(p)[a] for p in c) / 8 for a in range(3)])
                    ug.InsertNextCell(vtk.VTK_PYRAMID, 5, [c[0], c[1], c[2], c[3], centre])
                    for face in ([c[4], c[7], c[6], c[5]], [c[0], c[4], c[5], c[1]], [c[1], c[5], c[6], c[2]],
                                 [c[2], c[6], c[7], c[3]], [c[3], c[7], c[4], c[0]]):
                        ug.InsertNextCell(vtk.VTK_PYRAMID, 5, face + [centre])
                else:
                    ug.InsertNextCell(vtk.VTK_VOXEL, 8, [c[0], c[1], c[3], c[2], c[4], c[5], c[7], c[6]])
                n += 1
    s = vtk.vtkFloatArray()
    s.SetName("temperature")
    for p in range(pts.GetNumberOfPoints()):
        x, y, z = pts.GetPoint(p)
        s.InsertNextValue(10.0 * x + 3.0 * y * y + 7.0 * z)
    ug.GetPointData().SetScalars(s)
    return ug


def main():
    img = blob_image()
    legacy(img, "blob.vtk", vtk.vtkStructuredPointsWriter)
    write_vti(img, "blob_ascii.vti", "ascii")
    write_vti(img, "blob_binary.vti", "binary")
    write_vti(img, "blob_binary_zlib.vti", "binary", compressor="zlib")
    write_vti(img, "blob_appended.vti", "appended")
    write_vti(img, "blob_appended_zlib64.vti", "appended", compressor="zlib", header64=True)
    write_vti(img, "blob_appended_base64.vti", "appended", encode=True)
    write_vti(img, "blob_bigendian_zlib.vti", "appended", compressor="zlib", big_endian=True)

    # A wavelet image as four pieces of a .pvti (the writer asks its source for each), and whole.
    src = vtk.vtkRTAnalyticSource()
    src.SetWholeExtent(0, 13, 0, 11, 0, 9)
    pw = vtk.vtkXMLPImageDataWriter()
    pw.SetFileName(path("wavelet4.pvti"))
    pw.SetInputConnection(src.GetOutputPort())
    pw.SetNumberOfPieces(4)
    pw.SetStartPiece(0)
    pw.SetEndPiece(3)
    pw.SetDataModeToAppended()
    pw.SetCompressorTypeToZLib()
    assert pw.Write() == 1
    src.UpdateWholeExtent()
    legacy(src.GetOutput(), "wavelet_image.vtk", vtk.vtkStructuredPointsWriter)

    ug = cells_grid()
    legacy(ug, "cells.vtk", vtk.vtkUnstructuredGridWriter)
    write_vtu(ug, "cells_ascii.vtu", "ascii")
    write_vtu(ug, "cells_binary_zlib.vtu", "binary", compressor="zlib")
    write_vtu(ug, "cells_appended.vtu", "appended", header64=True, big_endian=True)

    # Tetrahedra of a wavelet, whole and in 3 pieces (the writer asks its source for each).
    src = vtk.vtkRTAnalyticSource()
    src.SetWholeExtent(0, 8, 0, 6, 0, 5)
    tets = vtk.vtkDataSetTriangleFilter()
    tets.SetInputConnection(src.GetOutputPort())
    tets.Update()
    whole = tets.GetOutput()
    legacy(whole, "wavelet.vtk", vtk.vtkUnstructuredGridWriter)
    write_vtu(whole, "wavelet.vtu", "appended", compressor="zlib")
    # Pieces cut from that one mesh (so they agree on their shared faces), with a layer of ghost cells.
    piece = vtk.vtkExtractUnstructuredGridPiece()
    piece.SetInputData(whole)
    pw = vtk.vtkXMLPUnstructuredGridWriter()
    pw.SetFileName(path("wavelet3.pvtu"))
    pw.SetInputConnection(piece.GetOutputPort())
    pw.SetGhostLevel(1)
    pw.SetNumberOfPieces(3)
    pw.SetStartPiece(0)
    pw.SetEndPiece(2)
    pw.SetDataModeToAppended()
    pw.SetCompressorTypeToZLib()
    assert pw.Write() == 1


if __name__ == "__main__":
    main()
