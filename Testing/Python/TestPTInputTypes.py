#!/usr/bin/env python3
"""The mapper takes any vtkDataSet, as its documentation says (issue #12 item 10).

Before, its base class refused image data through SetInputData (an error,
and the old input kept) and through SetInputConnection (the pipeline's port
wanted vtkUnstructuredGridBase), and SetInputData(None) raised an
ambiguous-call TypeError in Python. Checked here:
- image data (vtkRTAnalyticSource) through SetInputData and through
  SetInputConnection renders, both methods, no error, the float image equal
  to that of the same data tetrahedralized beforehand with vtkPTTetrahedralize;
- SetInputData(None) disconnects; a render then draws nothing and says
  nothing (as VTK's mappers; the executive no longer calls the port missing);
- polygonal data gets one clear error (no 3-D cells), not a silent blank.

Run with /usr/bin/python3 (PYTHONPATH = the build's site-packages) under a
display. Exit status 0 pass, 1 fail.
"""
import sys

import numpy as np
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkFiltersCore import vtkElevationFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow, vtkRenderer,
                                         vtkVolume, vtkVolumeProperty)

import projectedtetra as pt
from projectedtetra.images import to_numpy

FAILURES = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        FAILURES.append(what)


def main():
    wavelet = vtkRTAnalyticSource()
    wavelet.SetWholeExtent(-6, 6, -6, 6, -6, 6)
    wavelet.Update()
    image = wavelet.GetOutput()
    tetrahedralize = pt.vtkPTTetrahedralize()
    tetrahedralize.SetInputData(image)
    tetrahedralize.Update()
    tets = tetrahedralize.GetOutput()

    color = vtkColorTransferFunction()
    color.AddRGBPoint(37, 0, 0, 1)
    color.AddRGBPoint(277, 1, 1, 0)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(37, 0.0)
    opacity.AddPoint(277, 0.5)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(2.0)

    renderer = vtkRenderer()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(120, 100)
    window.AddRenderer(renderer)

    def render(mapper_setup, method):
        mapper = pt.vtkPTVolumeMapper()
        mapper.SetMethod(method)
        mapper.CaptureVolumeImageOn()
        errors = []

        @calldata_type(VTK_STRING)
        def on_error(obj, event, message):
            errors.append(str(message))

        mapper.AddObserver(vtkCommand.ErrorEvent, on_error)
        mapper_setup(mapper)
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        renderer.AddVolume(volume)
        renderer.ResetCamera(tets.GetBounds())
        window.Render()
        window.Render()
        captured = mapper.GetLastVolumeImage()
        pixels = None
        if captured.GetPointData().GetScalars() is not None:
            pixels = to_numpy(captured).astype(np.float64)
        renderer.RemoveVolume(volume)
        mapper.ReleaseGraphicsResources(window)
        return pixels, mapper, errors

    for method in (pt.vtkPTVolumeMapper.CLASSIC, pt.vtkPTVolumeMapper.EXACT):
        name = pt.vtkPTVolumeMapper.GetMethodName(method)
        expected, _, errors = render(lambda m: m.SetInputData(tets), method)
        check(expected is not None and expected[..., 3].max() > 0.1 and not errors,
              "%s: the tetrahedralized wavelet renders" % name)
        for how, setup in (("SetInputData", lambda m: m.SetInputData(image)),
                           ("SetInputConnection",
                            lambda m: m.SetInputConnection(wavelet.GetOutputPort()))):
            pixels, mapper, errors = render(setup, method)
            same = pixels is not None and expected is not None and \
                float(np.abs(pixels - expected).max()) <= 1e-6
            check(same and not errors and mapper.GetNumberOfTetrahedra() == tets.GetNumberOfCells(),
                  "%s, image data through %s: %d tetrahedra, the same image, %d error(s)%s"
                  % (name, how, mapper.GetNumberOfTetrahedra(), len(errors),
                     (": " + errors[0]) if errors else ""))

    # None disconnects (no TypeError); nothing to draw.
    def disconnected(mapper):
        mapper.SetInputData(image)
        mapper.SetInputData(None)
    try:
        pixels, mapper, errors = render(disconnected, pt.vtkPTVolumeMapper.CLASSIC)
        check(mapper.GetDataSetInput() is None and pixels is None and not errors,
              "SetInputData(None): disconnected, nothing drawn, no error (%s)" % errors)
    except TypeError as e:
        check(False, "SetInputData(None) raised %s" % e)

    # Polygonal data: one clear error.
    sphere = vtkSphereSource()
    elevation = vtkElevationFilter()  # point scalars, so that only the cells are wrong
    elevation.SetInputConnection(sphere.GetOutputPort())
    elevation.Update()
    pixels, mapper, errors = render(lambda m: m.SetInputData(elevation.GetOutput()),
                                    pt.vtkPTVolumeMapper.CLASSIC)
    check(len(errors) == 1 and "no 3-D cells" in errors[0],
          "polygonal data: one error over two frames (%s)" % errors)

    print("TestPTInputTypes: %d failure(s)" % len(FAILURES))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
