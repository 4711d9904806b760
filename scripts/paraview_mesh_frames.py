"""The ParaView side of scripts/bench.sh irregular-mpi, as ParaView's users run
it: `mpirun -np P pvbatch paraview_mesh_frames.py XYZ Q FIELD WxH FRAMES OUT.json`
under Xvfb. The PLOT3D grid is read, tetrahedralized (the same 5 tetrahedra
per hexahedron as pvr), redistributed among the ranks (RedistributeDataSet),
and volume rendered with the unstructured-grid volume mapper; IceT composites.
FRAMES views about the Y axis through 360 degrees, as pvr's --rotate 0,1,0
0,360:FRAMES; each Render() is timed (rank 0 writes the times)."""
import json
import sys
import time

from paraview.simple import (CreateRenderView, GetColorTransferFunction, GetOpacityTransferFunction, MergeBlocks,
                             PLOT3DReader, RedistributeDataSet, Render, SaveScreenshot, Show, Tetrahedralize)
from paraview import servermanager

xyz, q, field, size, frames, out = sys.argv[1:7]
width, height = (int(v) for v in size.split("x"))
frames = int(frames)
names = {"density": "Density", "pressure": "Pressure"}

reader = PLOT3DReader(FileName=xyz, QFileName=[q])
if field == "pressure":
    reader.Functions = [110]  # pressure is computed from Q
tets = Tetrahedralize(Input=MergeBlocks(Input=reader))
parts = RedistributeDataSet(Input=tets)
parts.UpdatePipeline()
info = parts.GetDataInformation()
lo, hi = info.GetPointDataInformation().GetArrayInformation(names[field]).GetComponentRange(0)

view = CreateRenderView()
view.ViewSize = [width, height]
view.OrientationAxesVisibility = 0
display = Show(parts, view)
display.SetRepresentationType("Volume")
display.ColorArrayName = ["POINTS", names[field]]
colours = GetColorTransferFunction(names[field])
opacity = GetOpacityTransferFunction(names[field])
# The benchmark's transfer function (scripts/bench_irregular_mpi.py), spread over the field's range.
span = hi - lo
colours.RGBPoints = [lo, 0.0, 0.0, 1.0, lo + 0.3 * span, 0.2, 0.9, 0.3, lo + 0.6 * span, 1.0, 1.0, 0.0, hi, 1.0, 0.0, 0.0]
opacity.Points = [lo, 0.0, 0.5, 0.0, lo + 0.3 * span, 0.2, 0.5, 0.0, lo + 0.6 * span, 0.5, 0.5, 0.0, hi, 0.9, 0.5, 0.0]
bounds = info.GetBounds()
diagonal = ((bounds[1] - bounds[0]) ** 2 + (bounds[3] - bounds[2]) ** 2 + (bounds[5] - bounds[4]) ** 2) ** 0.5
display.ScalarOpacityUnitDistance = diagonal / 100.0  # pvr's default unit length
view.ResetCamera()
camera = view.GetActiveCamera()
Render(view)  # the first frame builds the mapper's structures: timed apart
times = []
for f in range(frames):
    camera.Azimuth(360.0 / frames)
    t0 = time.perf_counter()
    Render(view)
    times.append(time.perf_counter() - t0)
SaveScreenshot(out.replace(".json", ".png"), view)
controller = servermanager.vtkProcessModule.GetProcessModule().GetGlobalController()
if controller is None or controller.GetLocalProcessId() == 0:
    with open(out, "w") as f:
        json.dump({"frame_seconds": times, "cells": info.GetNumberOfCells(),
                   "processes": controller.GetNumberOfProcesses() if controller else 1}, f)
