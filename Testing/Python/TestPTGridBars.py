#!/usr/bin/env python3
"""The mapper's grid bars (SetGridBars, the paper's section 4): invariants, both methods.

usage: TestPTGridBars.py [--output-dir DIR]

Issue #14 item 4. The accuracy scenes grid_bars and fertility_grid_bars hold
the exact method with bars to the reference with the same bars as opaque
geometry; this test holds what does not need the reference, for both
methods (classic, exact) and the maximum intensity mode:

- bars off: GridBars 0 after 3 (and a colour and width set) renders the
  window and the float volume image bit for bit as a mapper that never had
  bars;
- the bars are the bars: with a volume property that makes every cell
  transparent, the window (colour and depth) with the mapper's bars equals,
  bit for bit, a window with no volume and an actor of vtkPTGridBarsSource on
  the mesh's bounds, with the bars' colour and the same user matrix as the
  volume's (a rotation, a scale and a translation);
- the volume behind a bar is not visible: where the bars lie in front of
  the mesh's front surface (its boundary drawn opaque, the depth buffers
  compared with a margin of 1e-3), the float volume image is exactly 0 and
  the window pixel is the bars-alone window's pixel;
- the volume in front of a bar is: somewhere on a bar the window differs
  from the bars alone (the bars behind the mesh are seen through it);
- width 0 draws no bars; GridBars is clamped to [0, 100]; PrintSelf says it.

Run with /usr/bin/python3 (PYTHONPATH = the build's site-packages) under a
display. Exit status 0 pass, 1 fail.
"""
import argparse
import os
import sys

import numpy as np
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkCamera, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer, vtkVolume, vtkVolumeProperty)

import projectedtetra as pt
from projectedtetra.images import grab_depth, grab_rgb, to_numpy, write_png

SIZE = (200, 160)
FAILURES = []
BAR_COLOR = (1.0, 0.9, 0.3)


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        FAILURES.append(what)


MESH = pt.vtkPTBuiltInScene.NewMesh()
MESH.GetPointData().SetActiveScalars("density")


def camera():
    cam = vtkCamera()
    pt.vtkPTBuiltInScene.ConfigureCamera(cam, MESH.GetBounds())
    cam.Zoom(0.7)  # the whole box in view
    return cam


def builtin_property():
    prop = vtkVolumeProperty()
    pt.vtkPTBuiltInScene.ConfigureProperty(prop)
    return prop


def render(props, cam, capture_mapper=None, rate=None):
    """(RGB uint8, depth float, the mapper's float volume image or None) of a window with
    `props` (volumes and actors) seen by `cam`."""
    renderer = vtkRenderer()
    renderer.SetBackground(0.1, 0.1, 0.2)
    renderer.SetActiveCamera(cam)
    for prop in props:
        if isinstance(prop, vtkVolume):
            renderer.AddVolume(prop)
        else:
            renderer.AddActor(prop)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*SIZE)
    window.AddRenderer(renderer)
    if capture_mapper is not None:
        capture_mapper.CaptureVolumeImageOn()
    window.Render()
    rgb, depth = grab_rgb(window), grab_depth(window)
    volume = None
    if capture_mapper is not None:
        volume = to_numpy(capture_mapper.GetLastVolumeImage()).copy()
    window.Finalize()
    return rgb, depth, volume


def mapper_for(method, blend=None):
    mapper = pt.vtkPTVolumeMapper()
    mapper.SetInputData(MESH)
    mapper.SetMethod(method)
    if blend is not None:
        mapper.SetBlendMode(blend)
    return mapper


def volume_of(mapper, prop, matrix=None):
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    if matrix is not None:
        volume.SetUserMatrix(matrix)
    return volume


def bars_actor(planes, width, matrix=None):
    source = pt.vtkPTGridBarsSource()
    source.SetBounds(MESH.GetBounds())
    source.SetNumberOfPlanes(planes)
    source.SetWidth(width)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*BAR_COLOR)
    if matrix is not None:
        actor.SetUserMatrix(matrix)
    return actor


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output-dir", default="")
    args = parser.parse_args()
    M = pt.vtkPTVolumeMapper
    cases = [("classic", M.CLASSIC, None), ("exact", M.EXACT, None),
             ("maximum", M.EXACT, M.MAXIMUM_INTENSITY_BLEND)]

    # The mesh's front surface, drawn opaque: where a bar is nearer, no
    # volume lies in front of it.
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputData(MESH)
    surface_mapper = vtkPolyDataMapper()
    surface_mapper.SetInputConnection(surface.GetOutputPort())
    surface_mapper.ScalarVisibilityOff()
    surface_actor = vtkActor()
    surface_actor.SetMapper(surface_mapper)
    _, mesh_depth, _ = render([surface_actor], camera())
    bars_rgb, bars_depth, _ = render([bars_actor(2, 0.01)], camera())
    on_bar = bars_depth < 1.0
    bar_in_front = bars_depth < mesh_depth - 1e-3
    print("bars cover %d pixels, %d of them in front of the mesh"
          % (int(on_bar.sum()), int(bar_in_front.sum())))
    check(bar_in_front.sum() > 500 and (on_bar & ~bar_in_front).sum() > 500,
          "the view has bars in front of the mesh and bars behind or inside it")

    for name, method, blend in cases:
        # Off: unchanged bit for bit.
        plain = mapper_for(method, blend)
        rgb0, _, vol0 = render([volume_of(plain, builtin_property())], camera(), plain)
        toggled = mapper_for(method, blend)
        toggled.SetGridBars(3)
        toggled.SetGridBarsColor(1, 0, 0)
        toggled.SetGridBarsWidth(0.02)
        toggled.SetGridBars(0)
        rgb1, _, vol1 = render([volume_of(toggled, builtin_property())], camera(), toggled)
        check(np.array_equal(rgb0, rgb1) and np.array_equal(vol0, vol1),
              "%s: GridBars 0 renders the window and the float image bit for bit as no bars"
              % name)

        # With bars.
        mapper = mapper_for(method, blend)
        mapper.SetGridBars(2)
        mapper.SetGridBarsWidth(0.01)
        mapper.SetGridBarsColor(*BAR_COLOR)
        rgb, depth, vol = render([volume_of(mapper, builtin_property())], camera(), mapper)
        if args.output_dir:
            os.makedirs(args.output_dir, exist_ok=True)
            write_png(os.path.join(args.output_dir, "grid_bars_%s.png" % name), rgb)
        check(np.array_equal(depth, np.minimum(depth, bars_depth)) and
              np.array_equal(depth[on_bar], bars_depth[on_bar]),
              "%s: the window's depth is the bars' depth where they are" % name)
        hidden = vol[bar_in_front]
        check(np.all(hidden == 0.0),
              "%s: no volume in front of the bars nearer than the mesh (float image exactly 0 "
              "at %d pixels; largest %.3g)" % (name, hidden.shape[0], float(np.abs(hidden).max())))
        check(np.array_equal(rgb[bar_in_front], bars_rgb[bar_in_front]),
              "%s: there the window shows the bars alone" % name)
        seen_through = np.abs(rgb.astype(int) - bars_rgb.astype(int)).max(axis=2)[on_bar
                                                                                 & ~bar_in_front]
        check(np.count_nonzero(seen_through > 8) > 100,
              "%s: the bars behind the mesh are seen through the volume (%d pixels differ)"
              % (name, int(np.count_nonzero(seen_through > 8))))

    # The bars are the bars, in the volume's coordinates: a transparent
    # volume with a user matrix against an actor with the same matrix.
    transform = vtkTransform()
    transform.Translate(0.2, -0.1, 0.05)
    transform.RotateWXYZ(25, 0.3, 1, 0.2)
    transform.Scale(1.1, 0.9, 1.2)
    matrix = vtkMatrix4x4()
    matrix.DeepCopy(transform.GetMatrix())
    clear = builtin_property()
    clear.GetScalarOpacity().RemoveAllPoints()
    clear.GetScalarOpacity().AddPoint(0, 0)
    clear.GetScalarOpacity().AddPoint(1, 0)
    expected_rgb, expected_depth, _ = render([bars_actor(3, 0.008, matrix)], camera())
    for name, method, blend in cases:
        mapper = mapper_for(method, blend)
        mapper.SetGridBars(3)
        mapper.SetGridBarsWidth(0.008)
        mapper.SetGridBarsColor(*BAR_COLOR)
        rgb, depth, _ = render([volume_of(mapper, clear, matrix)], camera())
        if blend is None:
            check(np.array_equal(rgb, expected_rgb) and np.array_equal(depth, expected_depth),
                  "%s: a transparent volume with bars, under a user matrix, is the bars' actor "
                  "with that matrix, bit for bit (colour and depth)" % name)
        else:
            # The intensity modes draw every cell (a maximum of zero opacity is still empty).
            check(np.array_equal(depth, expected_depth),
                  "%s: the same depth as the bars' actor under the user matrix" % name)

    # Width 0, clamping, PrintSelf.
    mapper = mapper_for(M.EXACT)
    mapper.SetGridBars(2)
    mapper.SetGridBarsWidth(0.0)
    _, depth, _ = render([volume_of(mapper, clear)], camera())
    check(np.all(depth == 1.0), "width 0: no bars drawn")
    mapper.SetGridBars(1000)
    check(mapper.GetGridBars() == 100, "GridBars clamped to 100")
    mapper.SetGridBars(-1)
    check(mapper.GetGridBars() == 0, "GridBars clamped to 0")
    check("GridBars: 0 planes" in str(mapper), "PrintSelf says GridBars")

    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
