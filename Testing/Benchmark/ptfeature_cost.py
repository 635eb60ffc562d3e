#!/usr/bin/env python3
"""What a feature costs a frame against the plain volume, interleaved (issues #14 and #11).

usage: ptfeature_cost.py FEATURE [--input MESH --scalar NAME] [--scene DIR] [--density D]
                          [--planes N] [--size W H] [--frames F]

FEATURE: gridbars (SetGridBars(N), default 2), isosurfaces1 (one embedded
isosurface at the middle of the scalar range, opacity 0.5), isosurfaces3
(three, at 1/4, 1/2, 3/4), smoothed
(shading on with the smoothed per-point gradient, against shading with the
cell's gradient), shaded (shading on, cell gradient, against none),
earlytermination (SetEarlyRayTermination on against off; issue #11 item
4: prints how many frames were drawn front to back and the most saturated
fragments skipped a frame).
Two offscreen windows of the same size share one camera: one mapper plain,
one with the feature. The camera orbits F + 1 steps; at each step both
windows render, alternately, so load on the machine falls on both alike
(a new camera every step: no frame is a reused image); the first step
(compiling, uploading) is left out. Prints, for the exact and the classic
method, the median wall time of vtkRenderWindow::Render (with
WaitForCompletion) and the mapper's GetLastRenderTime, plain and with the
feature. Without --input: the built-in scene and its transfer function;
with it, a transfer function over the array's range, or with --scene the
transfer function and camera of a scene directory (tf.json, camera.json:
../shared/scene-format.md; the benchmark writes them to
results/.../scenes/NAME/VIEW). --density D divides the opacity unit
distance by D. Needs a display (xvfb-run).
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
import grid_bars  # noqa: E402 (the example's transfer function over a range)

FEATURES = ("gridbars", "isosurfaces1", "isosurfaces3", "smoothed", "shaded", "earlytermination")


def configure(mapper, feature, on, lo, hi, planes):
    """The feature on (or the plain volume it is compared with) on mapper."""
    if feature == "gridbars":
        mapper.SetGridBars(planes if on else 0)
    elif feature == "earlytermination":
        mapper.SetEarlyRayTermination(on)
    elif feature.startswith("isosurfaces"):
        count = int(feature[-1])
        if on:
            mapper.EmbeddedIsosurfacesOn()
            mapper.SetNumberOfIsosurfaces(count)
            for i in range(count):
                mapper.SetIsosurfaceValue(i, lo + (i + 1) * (hi - lo) / (count + 1))
            mapper.SetDefaultIsosurfaceOpacity(0.5)
    else:
        # Shading: smoothed against the cell gradient, or the cell gradient against none.
        mapper.SetShade(1 if (feature == "smoothed" or on) else 0)
        if feature == "smoothed":
            mapper.SetShadeGradient(mapper.SMOOTHED_GRADIENT if on else mapper.CELL_GRADIENT)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("feature", choices=FEATURES)
    parser.add_argument("--input")
    parser.add_argument("--scalar")
    parser.add_argument("--scene")
    parser.add_argument("--density", type=float, default=1.0)
    parser.add_argument("--planes", type=int, default=2)
    parser.add_argument("--size", type=int, nargs=2, default=(512, 512))
    parser.add_argument("--frames", type=int, default=6)
    args = parser.parse_args()
    if args.input:
        mesh = scene.tetrahedra(scene.read_dataset(args.input))
        if args.scalar:
            mesh.GetPointData().SetActiveScalars(args.scalar)
        lo, hi = mesh.GetPointData().GetScalars().GetRange()
        b = mesh.GetBounds()
        prop = grid_bars.transfer_function(
            lo, hi, sum((b[2 * k + 1] - b[2 * k]) ** 2 for k in range(3)) ** 0.5)
        name = os.path.basename(args.input)
    else:
        mesh = pt.vtkPTBuiltInScene.NewMesh()
        lo, hi = mesh.GetPointData().GetScalars().GetRange()
        prop = vtkVolumeProperty()
        pt.vtkPTBuiltInScene.ConfigureProperty(prop)
        name = "built-in scene"
    if args.scene:
        prop = scene.property_from_tf(scene.read_json(os.path.join(args.scene, "tf.json")))
        name += " (%s)" % args.scene
    prop.SetScalarOpacityUnitDistance(prop.GetScalarOpacityUnitDistance() / args.density)
    for method in (pt.vtkPTVolumeMapper.EXACT, pt.vtkPTVolumeMapper.CLASSIC):
        camera = vtkCamera()
        runs = []
        for on in (False, True):
            mapper = pt.vtkPTVolumeMapper()
            mapper.SetInputData(mesh)
            mapper.SetMethod(method)
            mapper.SynchronizeTimingOn()
            configure(mapper, args.feature, on, lo, hi, args.planes)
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
            # wall, own times; earlytermination: (front to back, fragments skipped)
            runs.append((window, renderer, mapper, [], [], []))
        if args.scene:
            scene.camera_from_dict(scene.read_json(os.path.join(args.scene, "camera.json")), camera)
        else:
            runs[0][1].ResetCamera()
        for step in range(args.frames + 1):
            camera.Azimuth(360.0 / (args.frames + 1))
            for window, renderer, mapper, wall, own, skipped in runs:
                if not args.scene:
                    renderer.ResetCameraClippingRange()
                start = time.perf_counter()
                window.Render()
                window.WaitForCompletion()
                if step > 0:
                    wall.append(time.perf_counter() - start)
                    own.append(mapper.GetLastRenderTime())
                    if args.feature == "earlytermination":
                        skipped.append((mapper.GetLastFrontToBack(),
                                        mapper.GetNumberOfSaturatedFragments()))
        (_, _, _, wall0, own0, _), (_, _, m1, wall1, own1, with_it) = runs
        print("%s, %s, %s: Render median %.3f s plain, %.3f s with it (%.2fx; mapper %.3f / "
              "%.3f s; %d triangles)"
              % (name, pt.vtkPTVolumeMapper.GetMethodName(method), args.feature,
                 statistics.median(wall0), statistics.median(wall1),
                 statistics.median(wall1) / statistics.median(wall0), statistics.median(own0),
                 statistics.median(own1), m1.GetNumberOfTrianglesDrawn()), flush=True)
        if args.feature == "earlytermination":
            print("    with it: %d of %d frames drawn front to back, saturated fragments skipped "
                  "a frame up to %d" % (sum(f for f, _ in with_it), len(with_it),
                                        max(n for _, n in with_it)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
