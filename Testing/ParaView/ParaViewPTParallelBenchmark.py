"""Time per frame of the Projected Tetrahedra mode on a large mesh, under
pvbatch on any number of ranks (Plugin/PARALLEL.md's table). Not a ctest
test: heavy (10M tetrahedra at --half 64), run by hand, once.

    [mpiexec -n N] /usr/bin/time -v pvbatch ParaViewPTParallelBenchmark.py \\
        --plugin PLUGIN.so [--half 64] [--method "Classic (1990)"|Exact] [--frames 2]

A Wavelet [-half, half-1]^3, tetrahedralized on the ranks by
"Tetrahedralize (Shirley-Tuchman)" (5 tetrahedra a hexahedron: 10,241,915
at --half 64), shown as Volume with the mode, coloured by RTData 37..277,
opacity 0 to 0.3, unit distance 2, 256x256. Prints one line "BIG {json}":
ranks, tetrahedra, the seconds of the pipeline, of the first frame (the
kd-tree, the redistribution, the mapper's mesh cache, the first sort and
draw) and of each later frame, 10 degrees of azimuth apart. Peak memory per
rank: /usr/bin/time -v's "Maximum resident set size", one per rank.
PYTHONPATH must hold the build's Python package (the mode's proxies need
only the plugin; the package is not used).
"""
import argparse
import json
import time

from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction,
                             GetOpacityTransferFunction, LoadPlugin, Render, Show, Wavelet)

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--half", type=int, default=64)
parser.add_argument("--method", default="Classic (1990)")
parser.add_argument("--frames", type=int, default=2)
args = parser.parse_args()

LoadPlugin(args.plugin, ns=globals())
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
start = time.time()
wavelet = Wavelet(WholeExtent=[-args.half, args.half - 1] * 3)
tets = TetrahedralizeShirleyTuchman(Input=wavelet)  # noqa: F821 (the plugin's proxy)
tets.UpdatePipeline()
pipeline = time.time() - start
cells = tets.GetDataInformation().GetNumberOfCells()

view = CreateView("RenderView")
view.ViewSize = [256, 256]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
display = Show(tets, view)
display.SetRepresentationType("Volume")
ColorBy(display, ("POINTS", "RTData"))
display.SelectMapper = "Projected Tetrahedra (Shirley-Tuchman)"
display.Method = args.method
lut = GetColorTransferFunction("RTData")
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(37.0, 277.0)
GetOpacityTransferFunction("RTData").Points = [37.0, 0.0, 0.5, 0.0, 277.0, 0.3, 0.5, 0.0]
display.ScalarOpacityUnitDistance = 2.0

start = time.time()
Render(view)
view.ResetCamera()
Render(view)
first = time.time() - start
frames = []
for _ in range(args.frames):
    view.GetActiveCamera().Azimuth(10.0)
    start = time.time()
    Render(view)
    frames.append(time.time() - start)
print("BIG " + json.dumps({"ranks": ranks, "tets": cells, "method": args.method,
                           "pipeline_s": round(pipeline, 2), "first_frame_s": round(first, 2),
                           "frames_s": [round(f, 2) for f in frames]}), flush=True)
