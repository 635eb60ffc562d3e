#!/usr/bin/env python3
"""Grid bars in a volume (Shirley & Tuchman 1990, section 4) with vtkPTVolumeMapper.

    /usr/bin/python3 Examples/Python/grid_bars.py                      # the built-in scene, a window
    /usr/bin/python3 Examples/Python/grid_bars.py --input fertility_ftetwild.vtu --scalar heat \\
        --planes 2 --output grid-bars.png                              # offscreen, to a PNG

The mapper draws the bars itself (SetGridBars: thin opaque boxes along the
data's bounding box and N evenly spaced planes per axis) as opaque geometry
before the volume, so the volume ends exactly at their surfaces: bars in
front of a cloud hide it, bars behind it are seen through it, which shows
where the transparent parts are. With PYTHONPATH set to the build's (or the
install's) lib/python3/site-packages, under a display (headless: xvfb-run).
"""
import argparse

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)
import vtkmodules.vtkInteractionStyle  # noqa: F401 (the interactor's default style)
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow,
                                         vtkRenderWindowInteractor, vtkRenderer, vtkVolume,
                                         vtkVolumeProperty, vtkWindowToImageFilter)

import projectedtetra as pt
from projectedtetra import scene


def transfer_function(lo, hi, diagonal):
    """Blue -> orange -> white over [lo, hi], two translucent bands and a faint haze."""
    color = vtkColorTransferFunction()
    color.AddRGBPoint(lo, 0.1, 0.2, 0.7)
    color.AddRGBPoint(lo + 0.5 * (hi - lo), 0.95, 0.45, 0.1)
    color.AddRGBPoint(hi, 1.0, 1.0, 0.9)
    opacity = vtkPiecewiseFunction()
    for t, a in [(0.0, 0.02), (0.3, 0.05), (0.35, 0.6), (0.4, 0.05), (0.65, 0.05), (0.7, 0.6),
                 (0.75, 0.05), (1.0, 0.3)]:
        opacity.AddPoint(lo + t * (hi - lo), a)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(diagonal / 20.0)
    prop.SetInterpolationTypeToLinear()
    return prop


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--input", help="a mesh (.vtu, .vtk, ...); default: the built-in scene")
    parser.add_argument("--scalar", help="the point array to render (default: active scalars)")
    parser.add_argument("--planes", type=int, default=2, help="planes per axis between the faces")
    parser.add_argument("--width", type=float, default=0.005,
                        help="a bar's side as a fraction of the bounds' diagonal")
    parser.add_argument("--method", choices=("classic", "exact"), default="exact")
    parser.add_argument("--size", type=int, nargs=2, default=(640, 480), metavar=("W", "H"))
    parser.add_argument("--output", help="write this PNG offscreen instead of opening a window")
    args = parser.parse_args()

    mapper = pt.vtkPTVolumeMapper()
    if args.input:
        mesh = scene.read_dataset(args.input)
        if args.scalar:
            mapper.SetScalarModeToUsePointFieldData()
            mapper.SelectScalarArray(args.scalar)
            lo, hi = mesh.GetPointData().GetArray(args.scalar).GetRange()
        else:
            lo, hi = mesh.GetPointData().GetScalars().GetRange()
        b = mesh.GetBounds()
        diagonal = sum((b[2 * k + 1] - b[2 * k]) ** 2 for k in range(3)) ** 0.5
        prop = transfer_function(lo, hi, diagonal)
    else:
        mesh = pt.vtkPTBuiltInScene.NewMesh()
        prop = vtkVolumeProperty()
        pt.vtkPTBuiltInScene.ConfigureProperty(prop)
    mapper.SetInputData(mesh)
    mapper.SetMethod(pt.vtkPTVolumeMapper.GetMethodFromName(args.method))
    # The grid bars: N planes per axis (0: none), their width and colour.
    mapper.SetGridBars(args.planes)
    mapper.SetGridBarsWidth(args.width)
    mapper.SetGridBarsColor(0.9, 0.9, 0.8)

    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.SetBackground(0.0, 0.0, 0.0)
    renderer.AddVolume(volume)
    camera = renderer.GetActiveCamera()
    camera.Azimuth(30)
    camera.Elevation(20)
    camera.OrthogonalizeViewUp()
    renderer.ResetCamera()
    camera.Zoom(1.3)
    window = vtkRenderWindow()
    window.SetSize(*args.size)
    window.AddRenderer(renderer)
    if args.output:
        window.SetOffScreenRendering(1)
        window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.ReadFrontBufferOff()
        writer = vtkPNGWriter()
        writer.SetFileName(args.output)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
        print("wrote %s: %d tetrahedra, %d grid bar planes per axis, %s method, %.2f s"
              % (args.output, mapper.GetNumberOfTetrahedra(), mapper.GetGridBars(), args.method,
                 mapper.GetLastRenderTime()))
        return 0
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    window.Render()
    interactor.Start()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
