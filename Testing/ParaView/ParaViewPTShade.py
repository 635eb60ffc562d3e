"""ParaView's Shade for our Volume mode: the panel's Shade and its coefficients reach
vtkPTVolumeMapper, light the volume with the view's lights, and give what the Python API
(a vtkVolumeProperty with Shade on) gives, through the mapper and through the reference.

    pvbatch ParaViewPTShade.py --plugin PLUGIN.so -T TEMPDIR

A tetrahedralized Wavelet shown as Volume with "Projected Tetrahedra
(Shirley-Tuchman)". ParaView 5.11's unstructured Volume representation has
no Shade of its own (its image one has), so the plugin's "Volume Lighting"
group adds Shade, Shade Ambient, Shade Diffuse, Shade Specular, Shade
Specular Power and Shade Gradient (vtkPTVolumeMapper::SetShade, the
coefficients, SetShadeGradient). Checked:
Shade defaults to off; on, it changes the image (by more than 0.05
somewhere); for both methods the mapper's float image of the volume
(CaptureVolumeImage) equals, within 1/255 everywhere, a plain VTK render
(no ParaView: vtkPTVolumeMapper in a vtkRenderer with ParaView's view's
lights, the camera, and a vtkVolumeProperty with Shade on and the same
coefficients: the Python API); for Exact it is within 1/255 of
vtkPTReferenceRenderer's exact image with the same lights (the light kit
ParaView's view has: camera lights of intensities below 1, VTK's general
lighting). Shade off again gives the unshaded image. Shade Gradient
defaults to Cell; Smoothed changes the Exact image (by more than 1/255) and
is within 1/255 of the reference lit by the smoothed gradient. Needs PYTHONPATH with
the build's site-packages.
"""
import argparse

import numpy as np
from paraview.simple import (GetColorTransferFunction, GetOpacityTransferFunction, LoadPlugin,
                             Render, Wavelet)
from ptparaviewtest import check, finish, python_api_image, volume_image, volume_view

PT_MODE = "Projected Tetrahedra (Shirley-Tuchman)"
SIZE = (300, 300)
MAX_ERROR = 1.0 / 255.0
COEFFICIENTS = dict(ShadeAmbient=0.2, ShadeDiffuse=0.6, ShadeSpecular=0.5, ShadeSpecularPower=20.0)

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
check(display.Shade == 0, "Shade defaults to off")
mapper = display.SMProxy.GetProperty("Shade").GetParent().GetClientSideObject()
check(mapper.GetClassName() == "vtkPTVolumeMapper", "Shade is the mapper's")
mapper.CaptureVolumeImageOn()
renderer = view.GetRenderer()


def python_property():
    """The same transfer function and shading through vtkVolumeProperty (the Python API)."""
    prop = vtkVolumeProperty()
    prop.SetColor(GetColorTransferFunction("RTData").GetClientSideObject())
    prop.SetScalarOpacity(GetOpacityTransferFunction("RTData").GetClientSideObject())
    prop.SetScalarOpacityUnitDistance(display.ScalarOpacityUnitDistance)
    prop.ShadeOn()
    prop.SetAmbient(COEFFICIENTS["ShadeAmbient"])
    prop.SetDiffuse(COEFFICIENTS["ShadeDiffuse"])
    prop.SetSpecular(COEFFICIENTS["ShadeSpecular"])
    prop.SetSpecularPower(COEFFICIENTS["ShadeSpecularPower"])
    return prop


def python_mapper_image(method):
    """vtkPTVolumeMapper outside ParaView, with the view's lights and camera."""
    return python_api_image(mapper, renderer, python_property(), method, SIZE, lights=True)


def reference(gradient=0):
    """The exact image with the view's lights (black background: RGB = C), row 0 at the top."""
    ref = projectedtetra.vtkPTReferenceRenderer()
    ref.SetShadeGradient(gradient)
    ref.SetInputData(mapper.GetInput())
    ref.SetScalarArrayName("RTData")
    ref.SetVolumeProperty(python_property())
    ref.SetLights(renderer.GetLights())
    ref.SetTwoSidedLighting(renderer.GetTwoSidedLighting())
    ref.SetCamera(renderer.GetActiveCamera())
    ref.SetSize(*SIZE)
    check(ref.Render() == 1, "the reference renders")
    return vtk_to_numpy(ref.GetImage()).reshape(SIZE[1], SIZE[0], 4).astype(float)


lights = renderer.GetLights()
lights.InitTraversal()
kinds = []
for _ in range(lights.GetNumberOfItems()):
    light = lights.GetNextItem()
    kinds.append("%s%s %.2f" % ({1: "head", 2: "camera", 3: "scene"}[light.GetLightType()],
                                "" if light.GetSwitch() else " (off)", light.GetIntensity()))
print("      the view's lights: %s; two-sided %d" % (", ".join(kinds),
                                                     renderer.GetTwoSidedLighting()))
exact_ref = reference()
for method, name in ((mapper.EXACT, "Exact"), (mapper.CLASSIC, "Classic (1990)")):
    display.Method = name
    display.Shade = 0
    Render(view)
    plain = volume_image(mapper)
    display.Shade = 1
    for key, value in COEFFICIENTS.items():
        setattr(display, key, value)
    Render(view)
    check(mapper.GetShade() == 1 and mapper.GetShadeSpecularPower() == 20.0,
          "%s: Shade and its coefficients reach the mapper" % name)
    shaded = volume_image(mapper)
    check(np.all(np.isfinite(shaded)), "%s: every pixel finite" % name)
    change = float(np.abs(shaded - plain).max())
    python = python_mapper_image(method)
    d_python = float(np.abs(shaded - python).max())
    d_ref = float(np.abs(shaded - exact_ref).max())
    print("      %s: Shade changes the image by up to %.3f; largest |ParaView - Python API| "
          "%.3e (%.4f/255); |ParaView - reference| %.3e (%.4f/255)"
          % (name, change, d_python, 255 * d_python, d_ref, 255 * d_ref))
    check(change > 0.05, "%s: Shade changes the image" % name)
    check(d_python < MAX_ERROR, "%s: ParaView's Shade gives the Python API's image" % name)
    if method == mapper.EXACT:
        check(d_ref < MAX_ERROR, "Exact: the shaded image within 1/255 of the reference")
    display.Shade = 0
    Render(view)
    check(float(np.abs(volume_image(mapper) - plain).max()) < 1e-6,
          "%s: Shade off gives the unshaded image again" % name)

# Shade Gradient 'Smoothed' (SetShadeGradient(SMOOTHED_GRADIENT)): Exact within
# 1/255 of the reference lit the same way, and different from the cell gradient's.
check(display.ShadeGradient == "Cell", "Shade Gradient defaults to Cell")
display.Method = "Exact"
display.Shade = 1
Render(view)
cell_image = volume_image(mapper)
display.ShadeGradient = "Smoothed"
Render(view)
check(mapper.GetShadeGradient() == mapper.SMOOTHED_GRADIENT, "Shade Gradient reaches the mapper")
smoothed = volume_image(mapper)
d_ref = float(np.abs(smoothed - reference(mapper.SMOOTHED_GRADIENT)).max())
change = float(np.abs(smoothed - cell_image).max())
print("      Exact, Shade Gradient Smoothed: changes the image by up to %.3f; |ParaView - reference| "
      "%.3e (%.4f/255)" % (change, d_ref, 255 * d_ref))
check(np.all(np.isfinite(smoothed)), "Smoothed: every pixel finite")
check(change > MAX_ERROR, "Smoothed: the image differs from the cell gradient's")
check(d_ref < MAX_ERROR, "Exact, Smoothed: within 1/255 of the reference")
display.ShadeGradient = "Cell"
display.Shade = 0
finish()
