"""ParaView's interactive and still renders of our mode, timed (a measurement, not a test).

    pvbatch pvinteractive.py --plugin PLUGIN.so --input MESH --scalar NAME
                             [--size 1024 768] [--method classic|exact] [--frames 5]
                             [--lod-threshold MB]

The mesh shown as Volume with Projected Tetrahedra, coloured by the scalar
(ParaView's default colour map and opacity ramp), the camera orbiting 2
degrees a frame: FRAMES interactive renders (the view's InteractiveRender,
what ParaView does while the mouse drags: it asks for 5 frames a second),
then FRAMES still renders (StillRender, when the mouse is released). Prints
one JSON line: the median wall time of each kind, the mapper's image sample
distance, and whether the mapper drew the interactive renders at all (above
the view's LOD Threshold, 20 MB by default, ParaView shows its own stand-in
instead; --lod-threshold raises it, default 102400 MB, ParaView's maximum).
"""
import argparse
import json
import statistics
import time

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, LoadPlugin, OpenDataFile,
                             Render, Show)

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--input", required=True)
parser.add_argument("--scalar", required=True)
parser.add_argument("--size", type=int, nargs=2, default=[1024, 768])
parser.add_argument("--method", choices=["classic", "exact"], default="classic")
parser.add_argument("--frames", type=int, default=5)
parser.add_argument("--lod-threshold", type=float, default=102400.0)
args = parser.parse_args()

LoadPlugin(args.plugin, remote=False, ns=globals())
import projectedtetra  # noqa: E402,F401 (the mapper's getters)

reader = OpenDataFile(args.input)
view = CreateView("RenderView")
view.ViewSize = list(args.size)
view.OrientationAxesVisibility = 0
view.LODThreshold = args.lod_threshold
display = Show(reader, view)
display.SetRepresentationType("Volume")
ColorBy(display, ("POINTS", args.scalar))
GetColorTransferFunction(args.scalar).RescaleTransferFunctionToDataRange(True)
display.SelectMapper = "Projected Tetrahedra (Shirley-Tuchman)"
display.Method = "Exact" if args.method == "exact" else "Classic (1990)"
view.ResetCamera()
Render(view)
mapper = display.SMProxy.GetProperty("Method").GetParent().GetClientSideObject()
camera = view.GetActiveCamera()


def series(render):
    times, distances, drawn = [], [], 0
    for _ in range(args.frames):
        camera.Azimuth(2.0)
        before = mapper.GetMTime(), mapper.GetLastRenderTime(), mapper.GetLastRenderInteractive()
        start = time.perf_counter()
        render()
        times.append(time.perf_counter() - start)
        distances.append(mapper.GetLastImageSampleDistance())
        after = mapper.GetMTime(), mapper.GetLastRenderTime(), mapper.GetLastRenderInteractive()
        drawn += after != before
    return times, distances, drawn


Render(view)  # a still frame first, as when a drag starts
interactive, interactive_k, interactive_drawn = series(view.SMProxy.InteractiveRender)
interactive_by_mapper = mapper.GetLastRenderInteractive()
still, still_k, _ = series(view.SMProxy.StillRender)
print(json.dumps({
    "input": args.input.split("/")[-1], "tetrahedra": mapper.GetNumberOfTetrahedra(),
    "method": args.method, "size": args.size, "lod_threshold_mb": args.lod_threshold,
    "interactive": {"median_s": statistics.median(interactive), "image_sample_distance":
                    statistics.median(interactive_k), "drawn_by_the_mapper": bool(interactive_by_mapper)},
    "still": {"median_s": statistics.median(still), "image_sample_distance": statistics.median(still_k)},
}))
