"""The ParaView side of scripts/bench.sh time, as ParaView's users play a
series: `mpirun -np P pvbatch paraview_series_frames.py SERIES.pvd WxH STEPS OUT.json`
under Xvfb. The .pvd is read with ParaView's PVD reader, volume rendered with
the default volume mapper over the first step's range, and played with
`for t in times: view.ViewTime = t; Render()`, each Render() timed (rank 0 writes)."""
import json
import sys
import time

from paraview import servermanager
from paraview.simple import (CreateRenderView, GetAnimationScene, GetColorTransferFunction, GetOpacityTransferFunction,
                             PVDReader, Render, Show)

series, size, steps, out = sys.argv[1:5]
width, height = (int(v) for v in size.split("x"))
reader = PVDReader(FileName=series)
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)[: int(steps)]
view = CreateRenderView()
view.ViewSize = [width, height]
view.OrientationAxesVisibility = 0
display = Show(reader, view)
display.SetRepresentationType("Volume")
display.ColorArrayName = ["POINTS", "density"]
colours = GetColorTransferFunction("density")
opacity = GetOpacityTransferFunction("density")
colours.RGBPoints = [0, 0, 0, 1, 80, 0.2, 0.9, 0.3, 160, 1, 1, 0, 255, 1, 0, 0]
opacity.Points = [0, 0, 0.5, 0, 40, 0.05, 0.5, 0, 160, 0.4, 0.5, 0, 255, 0.8, 0.5, 0]
view.ResetCamera()
start = time.perf_counter()
view.ViewTime = times[0]
Render(view)
first = time.perf_counter() - start
frame_seconds = []
for t in times[1:]:
    t0 = time.perf_counter()
    view.ViewTime = t
    Render(view)
    frame_seconds.append(time.perf_counter() - t0)
controller = servermanager.vtkProcessModule.GetProcessModule().GetGlobalController()
if controller is None or controller.GetLocalProcessId() == 0:
    with open(out, "w") as f:
        json.dump({"frame_seconds": frame_seconds, "first_seconds": first, "steps": len(times)}, f)
