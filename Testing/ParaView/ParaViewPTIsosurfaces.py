"""ParaView's panel for embedded isosurfaces in our Volume mode: Isosurfaces, Isosurface
Values and Isosurface Opacity reach vtkPTVolumeMapper and give what the Python API (the
vtkVolumeProperty's isovalues) gives, through the mapper and through the reference.

    pvbatch ParaViewPTIsosurfaces.py --plugin PLUGIN.so -T TEMPDIR

A tetrahedralized Wavelet shown as Volume with "Projected Tetrahedra
(Shirley-Tuchman)". ParaView 5.11's unstructured Volume representation has
no isosurface values (its image one has), so the plugin's "Volume
Isosurfaces" group adds them (vtkPTVolumeMapper::SetEmbeddedIsosurfaces,
SetNumberOfIsosurfaces / SetIsosurfaceValue as vtkImageVolumeRepresentation
names them, SetDefaultIsosurfaceOpacity). Checked: off by default; on with
two values, they reach the mapper and change the image (by more than 0.05
somewhere); for both methods the mapper's float image (CaptureVolumeImage)
equals, within 1/255 everywhere, a plain VTK render with a
vtkVolumeProperty holding the same isovalues (the Python API); for Exact it
is within 1/255 of vtkPTReferenceRenderer's. Isosurfaces off again gives the
plain image. Needs PYTHONPATH with the build's site-packages.
"""
import argparse

import numpy as np
from paraview.simple import (GetColorTransferFunction, GetOpacityTransferFunction, LoadPlugin,
                             Render, Wavelet)
from ptparaviewtest import check, finish, python_api_image, volume_image, volume_view

PT_MODE = "Projected Tetrahedra (Shirley-Tuchman)"
SIZE = (300, 300)
MAX_ERROR = 1.0 / 255.0
VALUES = [120.0, 190.0]
OPACITY = 0.45

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("-T", dest="tempdir", required=True)
args = parser.parse_args()
LoadPlugin(args.plugin, ns=globals())

import projectedtetra  # noqa: E402 (after the plugin: the same libraries)
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkVolumeProperty  # noqa: E402

source = Wavelet(WholeExtent=[-8, 7, -8, 7, -8, 7])
tets = TetrahedralizeShirleyTuchman(Input=source)  # noqa: F821 (the plugin's filter)
tets.UpdatePipeline()
view, display, _ = volume_view(tets, "POINTS", PT_MODE, SIZE)
check(display.SelectMapper == PT_MODE, "our mode is selected")
check(display.EmbeddedIsosurfaces == 0, "Isosurfaces default to off")
mapper = display.SMProxy.GetProperty("EmbeddedIsosurfaces").GetParent().GetClientSideObject()
check(mapper.GetClassName() == "vtkPTVolumeMapper", "Isosurfaces are the mapper's")
mapper.CaptureVolumeImageOn()
renderer = view.GetRenderer()


def python_property():
    """The same transfer function and isovalues through vtkVolumeProperty (the Python API)."""
    prop = vtkVolumeProperty()
    prop.SetColor(GetColorTransferFunction("RTData").GetClientSideObject())
    prop.SetScalarOpacity(GetOpacityTransferFunction("RTData").GetClientSideObject())
    prop.SetScalarOpacityUnitDistance(display.ScalarOpacityUnitDistance)
    prop.GetIsoSurfaceValues().SetNumberOfContours(len(VALUES))
    for i, v in enumerate(VALUES):
        prop.GetIsoSurfaceValues().SetValue(i, v)
    return prop


def python_mapper_image(method):
    """vtkPTVolumeMapper outside ParaView, with the view's camera."""
    def isosurfaces(ours):
        ours.SetEmbeddedIsosurfaces(1)
        ours.SetDefaultIsosurfaceOpacity(OPACITY)

    return python_api_image(mapper, renderer, python_property(), method, SIZE, isosurfaces)


def reference():
    """The exact image (black background: RGB = C), row 0 at the top."""
    ref = projectedtetra.vtkPTReferenceRenderer()
    ref.SetInputData(mapper.GetInput())
    ref.SetScalarArrayName("RTData")
    ref.SetVolumeProperty(python_property())
    ref.SetEmbeddedIsosurfaces(1)
    ref.SetDefaultIsosurfaceOpacity(OPACITY)
    ref.SetCamera(renderer.GetActiveCamera())
    ref.SetSize(*SIZE)
    check(ref.Render() == 1, "the reference renders")
    return vtk_to_numpy(ref.GetImage()).reshape(SIZE[1], SIZE[0], 4).astype(float)


exact_ref = reference()
for method, name in ((mapper.EXACT, "Exact"), (mapper.CLASSIC, "Classic (1990)")):
    display.Method = name
    display.EmbeddedIsosurfaces = 0
    Render(view)
    plain = volume_image(mapper)
    display.EmbeddedIsosurfaces = 1
    display.IsosurfaceValues = VALUES
    display.IsosurfaceOpacity = OPACITY
    Render(view)
    check(mapper.GetEmbeddedIsosurfaces() == 1 and mapper.GetNumberOfIsosurfaces() == 2 and
          mapper.GetIsosurfaceValue(1) == VALUES[1] and
          mapper.GetDefaultIsosurfaceOpacity() == OPACITY,
          "%s: the isosurfaces reach the mapper" % name)
    iso = volume_image(mapper)
    check(np.all(np.isfinite(iso)), "%s: every pixel finite" % name)
    change = float(np.abs(iso - plain).max())
    python = python_mapper_image(method)
    d_python = float(np.abs(iso - python).max())
    d_ref = float(np.abs(iso - exact_ref).max())
    print("      %s: the isosurfaces change the image by up to %.3f; largest |ParaView - Python "
          "API| %.3e (%.4f/255); |ParaView - reference| %.3e (%.4f/255)"
          % (name, change, d_python, 255 * d_python, d_ref, 255 * d_ref))
    check(change > 0.05, "%s: the isosurfaces change the image" % name)
    check(d_python < MAX_ERROR, "%s: ParaView's isosurfaces give the Python API's image" % name)
    if method == mapper.EXACT:
        check(d_ref < MAX_ERROR, "Exact: the image within 1/255 of the reference")
    display.EmbeddedIsosurfaces = 0
    Render(view)
    check(float(np.abs(volume_image(mapper) - plain).max()) < 1e-6,
          "%s: Isosurfaces off gives the plain image again" % name)
finish()
