#!/usr/bin/env python3
"""Writes the XDMF test files in this folder with h5py (the heavy data) and VTK
(the datasets, read from ../time_series, and the .vtu references): run once, with
python3 -m venv v && v/bin/pip install vtk==9.7.1 numpy h5py &&
v/bin/python tests/data/xdmf/make_xdmf.py. The XML is written here as XDMF 3
writers (dolfinx's XDMFFile, ParaView's) write it.

  blob.xdmf/.h5   a temporal collection of the 4 steps of ../time_series/blob_NNNN.vti:
                  3DCoRectMesh, ORIGIN_DXDYDZ, node "density" (float32)
  wave.xdmf/.h5   the 4 steps of ../time_series/wave_NNNN.vtu as dolfinx writes a series:
                  the mesh (Tetrahedron, XYZ) in the first grid, xi:included by the others
  mixed.xdmf/.h5  one grid of Mixed cells (2 hexahedra, 2 tetrahedra, a pyramid);
                  mixed.vtu: the same cells written by VTK
  hexes.xdmf      the 2 hexahedra as TopologyType Hexahedron, the data inline (Format XML);
                  hexes.vtu: the same by VTK
  bad_size.xdmf   an attribute whose HDF5 dataset is shorter than its Dimensions
  bad_type.xdmf   an attribute whose HDF5 dataset holds strings
"""
import os

import h5py
import numpy as np
import vtk
from vtk.util import numpy_support

here = os.path.dirname(os.path.abspath(__file__))
series = os.path.join(here, "..", "time_series")
HEAD = '<?xml version="1.0"?>\n<Xdmf Version="3.0" xmlns:xi="http://www.w3.org/2001/XInclude">\n<Domain>\n'
TAIL = "</Domain>\n</Xdmf>\n"


def path(name):
    return os.path.join(here, name)


def read(reader_class, name):
    r = reader_class()
    r.SetFileName(os.path.join(series, name))
    r.Update()
    return r.GetOutput()


def blob():
    grids = []
    with h5py.File(path("blob.h5"), "w") as h5:
        for s in range(4):
            img = read(vtk.vtkXMLImageDataReader, "blob_%04d.vti" % s)
            nx, ny, nz = img.GetDimensions()
            values = numpy_support.vtk_to_numpy(img.GetPointData().GetArray("density")).reshape(nz, ny, nx)
            h5.create_dataset("step_%d/density" % s, data=values.astype(np.float32))
            sx, sy, sz = img.GetSpacing()
            grids.append(
                '<Grid Name="blob" GridType="Uniform">\n<Time Value="%r"/>\n'
                '<Topology TopologyType="3DCoRectMesh" Dimensions="%d %d %d"/>\n'
                '<Geometry GeometryType="ORIGIN_DXDYDZ">\n'
                '<DataItem Dimensions="3" Format="XML">0 0 0</DataItem>\n'
                '<DataItem Dimensions="3" Format="XML">%r %r %r</DataItem>\n</Geometry>\n'
                '<Attribute Name="density" Center="Node" AttributeType="Scalar">\n'
                '<DataItem Dimensions="%d %d %d" NumberType="Float" Precision="4" Format="HDF">blob.h5:/step_%d/density</DataItem>\n'
                "</Attribute>\n</Grid>\n" % (0.5 * s, nz, ny, nx, sz, sy, sx, nz, ny, nx, s))
    with open(path("blob.xdmf"), "w") as f:
        f.write(HEAD + '<Grid Name="blob" GridType="Collection" CollectionType="Temporal">\n' + "".join(grids) +
                "</Grid>\n" + TAIL)


def grid_arrays(grid):
    points = numpy_support.vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
    cells = numpy_support.vtk_to_numpy(grid.GetCells().GetConnectivityArray()).astype(np.int64)
    return points, cells


def wave():
    grids = []
    with h5py.File(path("wave.h5"), "w") as h5:
        for s in range(4):
            g = read(vtk.vtkXMLUnstructuredGridReader, "wave_%04d.vtu" % s)
            points, cells = grid_arrays(g)
            n = g.GetNumberOfCells()
            field = numpy_support.vtk_to_numpy(g.GetPointData().GetArray("field")).astype(np.float64)
            h5.create_dataset("function/field/%d" % s, data=field)
            if s == 0:
                h5.create_dataset("mesh/topology", data=cells.reshape(n, 4))
                h5.create_dataset("mesh/geometry", data=points)
                mesh = ('<Topology TopologyType="Tetrahedron" NumberOfElements="%d" NodesPerElement="4">\n'
                        '<DataItem Dimensions="%d 4" NumberType="Int" Format="HDF">wave.h5:/mesh/topology</DataItem>\n'
                        '</Topology>\n<Geometry GeometryType="XYZ">\n'
                        '<DataItem Dimensions="%d 3" Format="HDF">wave.h5:/mesh/geometry</DataItem>\n</Geometry>\n'
                        % (n, n, len(points)))
            else:
                mesh = ('<xi:include xpointer="xpointer(/Xdmf/Domain/Grid[@GridType=\'Collection\']/'
                        'Grid[1]/*[self::Topology or self::Geometry])"/>\n')
            grids.append('<Grid Name="field" GridType="Uniform">\n' + mesh + '<Time Value="%r"/>\n'
                         '<Attribute Name="field" AttributeType="Scalar" Center="Node">\n'
                         '<DataItem Dimensions="%d 1" Format="HDF">wave.h5:/function/field/%d</DataItem>\n'
                         '</Attribute>\n</Grid>\n' % (0.5 * s, len(points), s))
    with open(path("wave.xdmf"), "w") as f:
        f.write(HEAD + '<Grid Name="field" GridType="Collection" CollectionType="Temporal">\n' + "".join(grids) +
                "</Grid>\n" + TAIL)


def mixed_grid():
    pts = vtk.vtkPoints()
    coords = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1, 2)]  # 12 points: two cubes side by side
    for c in coords:
        pts.InsertNextPoint(*c)
    for c in [(0, 0, 2), (1, 0, 2), (0, 1, 2), (1, 1, 2.2), (2.5, 0.5, 0.5)]:
        pts.InsertNextPoint(*c)
    idx = lambda x, y, z: x + 3 * y + 6 * z
    g = vtk.vtkUnstructuredGrid()
    g.SetPoints(pts)
    cells = []
    for x0 in (0, 1):
        hexa = [idx(x0, 0, 0), idx(x0 + 1, 0, 0), idx(x0 + 1, 1, 0), idx(x0, 1, 0),
                idx(x0, 0, 1), idx(x0 + 1, 0, 1), idx(x0 + 1, 1, 1), idx(x0, 1, 1)]
        cells.append((vtk.VTK_HEXAHEDRON, 9, hexa))
    cells.append((vtk.VTK_TETRA, 6, [idx(0, 0, 1), idx(1, 0, 1), idx(0, 1, 1), 12]))
    cells.append((vtk.VTK_TETRA, 6, [idx(1, 0, 1), idx(1, 1, 1), idx(0, 1, 1), 15]))
    cells.append((vtk.VTK_PYRAMID, 7, [idx(2, 0, 0), idx(2, 1, 0), idx(2, 1, 1), idx(2, 0, 1), 16]))
    for vtype, _, ids in cells:
        g.InsertNextCell(vtype, len(ids), ids)
    scal = np.array([np.sin(p[0]) + p[1] * p[2] + 0.3 * p[0] for p in [pts.GetPoint(i) for i in range(pts.GetNumberOfPoints())]])
    a = numpy_support.numpy_to_vtk(scal, deep=True)
    a.SetName("s")
    g.GetPointData().SetScalars(a)
    return g, cells, scal


def mixed():
    g, cells, scal = mixed_grid()
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetInputData(g)
    w.SetFileName(path("mixed.vtu"))
    w.Write()
    points = numpy_support.vtk_to_numpy(g.GetPoints().GetData()).astype(np.float64)
    stream = []
    for _, code, ids in cells:
        stream += [code] + ids
    with h5py.File(path("mixed.h5"), "w") as h5:
        h5.create_dataset("topology", data=np.array(stream, np.int32))
        h5.create_dataset("geometry", data=points)
        h5.create_dataset("s", data=scal)
        h5.create_dataset("short", data=scal[:-3])
        h5.create_dataset("names", data=np.array([b"a"] * len(scal)))
    body = ('<Grid Name="mixed" GridType="Uniform">\n'
            '<Topology TopologyType="Mixed" NumberOfElements="%d">\n'
            '<DataItem Dimensions="%d" NumberType="Int" Format="HDF">mixed.h5:/topology</DataItem>\n</Topology>\n'
            '<Geometry GeometryType="XYZ">\n<DataItem Dimensions="%d 3" Format="HDF">mixed.h5:/geometry</DataItem>\n'
            '</Geometry>\n<Attribute Name="s" Center="Node">\n'
            '<DataItem Dimensions="%d" Format="HDF">mixed.h5:/%s</DataItem>\n</Attribute>\n</Grid>\n')
    for name, data in (("mixed", "s"), ("bad_size", "short"), ("bad_type", "names")):
        with open(path(name + ".xdmf"), "w") as f:
            f.write(HEAD + body % (len(cells), len(stream), len(points), len(points), data) + TAIL)
    # The hexahedra alone, inline.
    hexes = vtk.vtkUnstructuredGrid()
    hexes.SetPoints(g.GetPoints())
    for vtype, _, ids in cells[:2]:
        hexes.InsertNextCell(vtype, len(ids), ids)
    hexes.GetPointData().SetScalars(g.GetPointData().GetScalars())
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetInputData(hexes)
    w.SetFileName(path("hexes.vtu"))
    w.Write()
    conn = " ".join(str(i) for _, _, ids in cells[:2] for i in ids)
    xyz = " ".join(repr(float(v)) for v in points.ravel())
    sv = " ".join(repr(float(v)) for v in scal)
    with open(path("hexes.xdmf"), "w") as f:
        f.write(HEAD + '<Grid Name="hexes" GridType="Uniform">\n'
                '<Topology TopologyType="Hexahedron" NumberOfElements="2">\n'
                '<DataItem Dimensions="2 8" NumberType="Int" Format="XML">%s</DataItem>\n</Topology>\n'
                '<Geometry GeometryType="XYZ">\n<DataItem Dimensions="%d 3" Format="XML">%s</DataItem>\n</Geometry>\n'
                '<Attribute Name="s" Center="Node">\n<DataItem Dimensions="%d" Format="XML">%s</DataItem>\n'
                '</Attribute>\n</Grid>\n' % (conn, len(points), xyz, len(points), sv) + TAIL)


blob()
wave()
mixed()
