#!/usr/bin/env python3
"""What grid bars (vtkPTVolumeMapper::SetGridBars) cost a frame, interleaved.

usage: gridbars_cost.py [--input MESH --scalar NAME] [--planes N] [--size W H] [--frames F]

Two offscreen windows of the same size share one camera: one mapper without
bars, one with SetGridBars(N). The camera orbits F + 1 steps; at each step
both windows render, alternately, so load on the machine falls on both
alike; the first step (shader compilation, the mesh's upload) is left out.
Prints, for the exact and the classic method, the median wall time of
vtkRenderWindow::Render (with WaitForCompletion) and the mapper's own
GetLastRenderTime, without and with bars. Without --input: the built-in
scene and its transfer function; with it, Examples/Python/grid_bars.py's transfer
function over the array's range. Needs a display (xvfb-run).
"""
import argparse
import os
import statistics
import sys
import time

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkRenderWindow, vtkRenderer, vtkVolume,
                                         vtkVolumeProperty)

import projectedtetra as pt
from projectedtetra import scene

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "Examples", "Python"))
import grid_bars  # noqa: E402 (the example's transfer function)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--input")
    parser.add_argument("--scalar")
    parser.add_argument("--planes", type=int, default=2)
    parser.add_argument("--size", type=int, nargs=2, default=(512, 512))
    parser.add_argument("--frames", type=int, default=6)
    args = parser.parse_args()
    if args.input:
        mesh = scene.read_dataset(args.input)
        if args.scalar:
            mesh.GetPointData().SetActiveScalars(args.scalar)
        lo, hi = mesh.GetPointData().GetScalars().GetRange()
        b = mesh.GetBounds()
        prop = grid_bars.transfer_function(
            lo, hi, sum((b[2 * k + 1] - b[2 * k]) ** 2 for k in range(3)) ** 0.5)
        name = os.path.basename(args.input)
    else:
        mesh = pt.vtkPTBuiltInScene.NewMesh()
        prop = vtkVolumeProperty()
        pt.vtkPTBuiltInScene.ConfigureProperty(prop)
        name = "built-in scene"
    for method in (pt.vtkPTVolumeMapper.EXACT, pt.vtkPTVolumeMapper.CLASSIC):
        camera = vtkCamera()
        runs = []
        for planes in (0, args.planes):
            mapper = pt.vtkPTVolumeMapper()
            mapper.SetInputData(mesh)
            mapper.SetMethod(method)
            mapper.SetGridBars(planes)
            mapper.SynchronizeTimingOn()
            volume = vtkVolume()
            volume.SetMapper(mapper)
            volume.SetProperty(prop)
            renderer = vtkRenderer()
            renderer.AddVolume(volume)
            renderer.SetActiveCamera(camera)
            window = vtkRenderWindow()
            window.SetOffScreenRendering(1)
            window.SetSize(*args.size)
            window.AddRenderer(renderer)
            runs.append((window, renderer, mapper, [], []))
        runs[0][1].ResetCamera()
        for step in range(args.frames + 1):
            camera.Azimuth(360.0 / (args.frames + 1))
            for window, renderer, mapper, wall, own in runs:
                renderer.ResetCameraClippingRange()
                start = time.perf_counter()
                window.Render()
                window.WaitForCompletion()
                if step > 0:
                    wall.append(time.perf_counter() - start)
                    own.append(mapper.GetLastRenderTime())
        (_, _, _, wall0, own0), (_, _, _, wall1, own1) = runs
        print("%s, %s: Render median %.3f s without bars, %.3f s with GridBars %d "
              "(mapper %.3f / %.3f s)"
              % (name, pt.vtkPTVolumeMapper.GetMethodName(method), statistics.median(wall0),
                 statistics.median(wall1), args.planes, statistics.median(own0),
                 statistics.median(own1)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
