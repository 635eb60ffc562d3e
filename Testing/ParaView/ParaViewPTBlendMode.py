"""ParaView's Blend Mode for our Volume mode: Maximum Intensity (and the other
intensity modes) reach vtkPTVolumeMapper and render what the reference does.

    pvbatch ParaViewPTBlendMode.py --plugin PLUGIN.so -T TEMPDIR

A tetrahedralized Wavelet shown as Volume with "Projected Tetrahedra
(Shirley-Tuchman)". The representation's Blend Mode (ParaView 5.11's
unstructured Volume representation has none of its own: the plugin's,
vtkVolumeMapper's values and names) lists Composite, Maximum, Minimum and
Average Intensity, defaults to Composite, and reaches the mapper. For each
intensity mode and both methods, the mapper's float image of the volume
(CaptureVolumeImage) must be within 1/255 of vtkPTReferenceRenderer's exact
image of the same mesh, colour map, opacity function and camera, everywhere,
with no sort (ordering None); the screenshot within 1/255 of the reference
rounded to 8 bits; and the maximum intensity image must not be the
composite one. Needs PYTHONPATH with the build's site-packages (the
reference renderer).
"""
import argparse
import os

import numpy as np
from paraview.simple import (GetColorTransferFunction, GetOpacityTransferFunction, LoadPlugin,
                             Render, SaveScreenshot, Wavelet)
from ptparaviewtest import check, finish, volume_image, volume_view

PT_MODE = "Projected Tetrahedra (Shirley-Tuchman)"
SIZE = (300, 300)
MAX_ERROR = 1.0 / 255.0

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("-T", dest="tempdir", required=True)
args = parser.parse_args()
LoadPlugin(args.plugin, ns=globals())

import projectedtetra  # noqa: E402 (after the plugin: the same libraries)
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkVolumeProperty  # noqa: E402

source = Wavelet(WholeExtent=[-8, 7, -8, 7, -8, 7])
tets = TetrahedralizeShirleyTuchman(Input=source)  # noqa: F821 (the plugin's filter)
tets.UpdatePipeline()
view, display, _ = volume_view(tets, "POINTS", PT_MODE, SIZE)
check(display.SelectMapper == PT_MODE, "our mode is selected")
check(list(display.GetProperty("BlendMode").Available)
      == ["Composite", "Maximum Intensity", "Minimum Intensity", "Average Intensity"],
      "Blend Mode lists %s" % list(display.GetProperty("BlendMode").Available))
check(display.BlendMode == "Composite", "Blend Mode defaults to Composite")
mapper = display.SMProxy.GetProperty("BlendMode").GetParent().GetClientSideObject()
check(mapper.GetClassName() == "vtkPTVolumeMapper", "Blend Mode is the mapper's")
mapper.CaptureVolumeImageOn()


def screenshot(name):
    path = os.path.join(args.tempdir, "ParaViewPTBlendMode_%s.png" % name)
    SaveScreenshot(path, view, ImageResolution=list(SIZE), TransparentBackground=0)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    w, h = reader.GetOutput().GetDimensions()[:2]
    rgb = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
    return rgb.reshape(h, w, 3)[::-1].astype(float) / 255.0


def reference(blend):
    """The exact image (black background: RGB = C), row 0 at the top."""
    prop = vtkVolumeProperty()
    prop.SetColor(GetColorTransferFunction("RTData").GetClientSideObject())
    prop.SetScalarOpacity(GetOpacityTransferFunction("RTData").GetClientSideObject())
    prop.SetScalarOpacityUnitDistance(display.ScalarOpacityUnitDistance)
    ref = projectedtetra.vtkPTReferenceRenderer()
    ref.SetInputData(mapper.GetInput())
    ref.SetScalarArrayName("RTData")
    ref.SetVolumeProperty(prop)
    ref.SetCamera(view.GetRenderer().GetActiveCamera())
    ref.SetSize(*SIZE)
    ref.SetBlendMode(blend)
    check(ref.Render() == 1, "the reference renders blend mode %d" % blend)
    return vtk_to_numpy(ref.GetImage()).reshape(SIZE[1], SIZE[0], 4).astype(float)


Render(view)
composite = volume_image(mapper)
for blend, name in ((1, "Maximum Intensity"), (2, "Minimum Intensity"), (3, "Average Intensity")):
    display.BlendMode = name
    check(mapper.GetBlendMode() == blend, "Blend Mode '%s' sets the mapper's %d" % (name, blend))
    for method in ("Exact", "Classic (1990)"):
        display.Method = method
        Render(view)
        ours = volume_image(mapper)
        exact = reference(blend)
        d = np.abs(ours - exact)
        window = np.abs(screenshot("%d_%s" % (blend, method[:5])) - np.round(255 * exact[..., :3])
                        / 255.0)
        shown = float((exact[..., 3] > 2.0 / 255.0).mean())
        print("      %s, %s: float largest |ours - reference| %.3e (%.4f/255), screenshot %.0f/255, "
              "%.1f%% of the pixels show the volume, ordering %d, sort %.4f s"
              % (name, method, d.max(), 255 * d.max(), 255 * window.max(), 100 * shown,
                 mapper.GetLastOrderingUsed(), mapper.GetLastSortTime()))
        check(shown > 0.05, "%s, %s: the volume shows" % (name, method))
        check(d.max() < MAX_ERROR, "%s, %s: the float image within 1/255 of the reference"
              % (name, method))
        check(window.max() <= MAX_ERROR + 1e-9, "%s, %s: the screenshot within 1/255 of the "
              "reference in 8 bits" % (name, method))
        check(mapper.GetLastOrderingUsed() == mapper.ORDERING_NONE
              and mapper.GetLastSortTime() == 0.0, "%s, %s: no sort" % (name, method))
        if blend == 1:
            check(np.abs(ours - composite).max() > 0.1,
                  "Maximum Intensity is not the composite image")
display.BlendMode = "Composite"
Render(view)
check(mapper.GetBlendMode() == 0 and mapper.GetLastOrderingUsed() != mapper.ORDERING_NONE,
      "back to Composite: the mapper sorts again")
finish()
