"""The VTK side of scripts/bench.sh peers, run by VTK 9.7.1's Python (the
benchmarks' virtual environment): `python vtk_peer_render.py CASE.json`.

CASE.json names the data, the mapper, the transfer function, the image size
and the views (pvr's: the camera of pvr's Camera class, orthographic, the
bounding sphere filling the image's shorter side over the zoom), and where the
first view's image and the frame times go. Every view is rendered once
untimed first (the mapper builds its structures then), then each view is timed
around RenderWindow.Render()."""
import json
import math
import sys
import time

import vtk


def rotation(axis, degrees):
    """pvr's rotation_matrix (Rodrigues), rows of a 3x3."""
    n = math.sqrt(sum(a * a for a in axis))
    x, y, z = (a / n for a in axis)
    r = math.radians(degrees)
    c, s, t = math.cos(r), math.sin(r), 1 - math.cos(r)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def apply(m, v):
    return [sum(m[i][j] * v[j] for j in range(3)) for i in range(3)]


def transfer_functions(points, span):
    """pvr's control points {s r g b o}; a step (two points at one scalar) is kept as
    a step 1e-6 of the range wide (VTK replaces a point given twice)."""
    colour, opacity = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
    last = None
    for s, r, g, b, o in points:
        if last is not None and s <= last:
            s = last + 1e-6 * span
        colour.AddRGBPoint(s, r, g, b)
        opacity.AddPoint(s, o)
        last = s
    colour.ClampingOn()
    opacity.ClampingOn()
    return colour, opacity


def volume_input(case):
    reader = vtk.vtkImageReader2()
    reader.SetFileName(case["raw"])
    reader.SetFileDimensionality(3)
    reader.FileLowerLeftOn()  # rows as stored, y up (by default the reader flips them)
    reader.SetDataScalarType({"uint8": vtk.VTK_UNSIGNED_CHAR, "uint16": vtk.VTK_UNSIGNED_SHORT,
                              "float32": vtk.VTK_FLOAT}[case["type"]])
    reader.SetDataByteOrderToLittleEndian()
    nx, ny, nz = case["dims"]
    reader.SetDataExtent(0, nx - 1, 0, ny - 1, 0, nz - 1)
    reader.SetDataSpacing(*case["spacing"])
    reader.SetDataOrigin(0, 0, 0)
    reader.Update()
    return reader.GetOutput()


def mesh_input(case):
    reader = vtk.vtkMultiBlockPLOT3DReader()
    reader.SetXYZFileName(case["xyz"])
    reader.SetQFileName(case["q"])
    reader.BinaryFileOn()
    reader.SetByteOrderToBigEndian()
    reader.SetHasByteCount(0)
    reader.SetIBlanking(0)
    reader.SetMultiGrid(0)
    reader.SetForceRead(1)
    reader.SetScalarFunctionNumber(100)  # density
    reader.Update()
    grid = reader.GetOutput().GetBlock(0)
    tets = vtk.vtkDataSetTriangleFilter()  # as ParaView's Tetrahedralize
    tets.SetInputData(grid)
    tets.TetrahedraOnlyOn()
    tets.Update()
    out = tets.GetOutput()
    out.GetPointData().SetActiveScalars("Density")
    return out


def main():
    with open(sys.argv[1]) as f:
        case = json.load(f)
    data = volume_input(case) if case["kind"] == "volume" else mesh_input(case)
    lo, hi = case["scalar_range"]
    colour, opacity = transfer_functions(case["tf"], hi - lo)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    prop.SetScalarOpacityUnitDistance(case["unit_distance"])
    mapper = {"fixed-point": vtk.vtkFixedPointVolumeRayCastMapper,
              "bunyk": vtk.vtkUnstructuredGridVolumeRayCastMapper,
              "zsweep": vtk.vtkUnstructuredGridVolumeZSweepMapper,
              "projected-tetrahedra": vtk.vtkProjectedTetrahedraMapper}[case["mapper"]]()
    mapper.SetInputData(data)
    if case["mapper"] == "fixed-point":
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetLockSampleDistanceToInputSpacing(0)
        mapper.SetSampleDistance(case["sample_distance"])
        mapper.SetImageSampleDistance(1.0)
    elif case["mapper"] in ("bunyk", "zsweep"):
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetImageSampleDistance(1.0)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(0, 0, 0)
    renderer.AddVolume(volume)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    width, height = case["size"]
    window.SetSize(width, height)
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    centre, radius, zoom = case.get("centre"), case.get("radius"), case["zoom"]
    if centre is None:  # a mesh: framed on its points' box, as pvr's MeshCamera
        b = data.GetBounds()
        centre = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
        radius = 0.5 * math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)

    def view(angle):
        m = rotation(case["axis"], angle)
        eye = apply(m, [0, 0, 2 * radius])
        camera.SetFocalPoint(*centre)
        camera.SetPosition(*[c + e for c, e in zip(centre, eye)])
        camera.SetViewUp(*apply(m, [0, 1, 0]))
        camera.SetParallelScale(radius / zoom)
        renderer.ResetCameraClippingRange()

    def timed(angle):
        view(angle)
        t0 = time.perf_counter()
        window.Render()
        return time.perf_counter() - t0

    # Each view's first render builds the mapper's structures: timed apart. A mapper
    # taking seconds a frame (over budget_seconds) is timed on one more frame only.
    first = [timed(case["angles"][0])]
    slow = first[0] > case.get("budget_seconds", 2.0)
    if not slow:
        first += [timed(a) for a in case["angles"][1:]]
    times = [timed(case["angles"][0])] if slow else [timed(a) for _ in range(case.get("repeats", 1)) for a in case["angles"]]
    if not slow:  # the first view again, for its image
        view(case["angles"][0])
        window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(case["png"])
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    cells = data.GetNumberOfCells() if case["kind"] == "mesh" else 0
    with open(case["out"], "w") as f:
        json.dump({"frame_seconds": times, "first_seconds": first, "cells": cells}, f)


main()
