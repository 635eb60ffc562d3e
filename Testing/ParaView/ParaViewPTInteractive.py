"""ParaView's interactive renders with our mode, run by pvbatch.

    pvbatch ParaViewPTInteractive.py --plugin PLUGIN.so -T TEMPDIR

A 16^3 tetrahedralized Wavelet shown as Volume with our mode (well below
ParaView's LOD threshold). Asserted:
- the mapper's properties for interaction are exposed (Auto Adjust Sample
  Distances, Image Sample Distance, Minimum / Maximum Image Sample
  Distance, the read-only Last Image Sample Distance) with VTK's
  defaults, advanced, and reach the mapper;
- a still render (Render) is a still frame for the mapper, at distance 1;
  an interactive render (the view's InteractiveRender: ParaView asks for 5
  frames a second) is an interactive one, at a distance within [1, 10];
  the still render after it is the first still image exactly (the float
  image of the volume);
- with the view's LOD Threshold at 0, ParaView's interactive render shows
  its own stand-in and never calls the mapper; with it raised (README,
  "Interactive rendering"), the mapper draws the interactive render;
- with auto-adjustment off, Image Sample Distance 3 is what every render
  is drawn at.
No timings are asserted. The mapper's getters need the build tree's Python
package on PYTHONPATH (ctest sets it).
Fails (a Python exception, exit status 1) when a check fails.
"""
import argparse

from paraview.simple import GetColorTransferFunction, LoadPlugin, Render, Tetrahedralize, Wavelet
from ptparaviewtest import check, finish, volume_view

PT_MODE = "Projected Tetrahedra (Shirley-Tuchman)"

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("-T", dest="tempdir", required=True)
args = parser.parse_args()


def volume_image(mapper):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    image = mapper.GetLastVolumeImage()
    scalars = image.GetPointData().GetScalars()
    return np.array(vtk_to_numpy(scalars)) if scalars is not None else None


def main():
    import numpy as np
    import projectedtetra  # noqa: F401 (the mapper's wrapping)

    source = Wavelet(WholeExtent=[-8, 7, -8, 7, -8, 7])
    tets = Tetrahedralize(Input=source)
    GetColorTransferFunction("RTData").RescaleTransferFunction(37.0, 277.0)
    view, display, _ = volume_view(tets, "POINTS", PT_MODE)
    proxy = display.SMProxy
    mapper = proxy.GetProperty("Method").GetParent().GetClientSideObject()

    for name, value in (("AutoAdjustSampleDistances", 1), ("ImageSampleDistance", 1.0),
                        ("MinimumImageSampleDistance", 1.0), ("MaximumImageSampleDistance", 10.0)):
        p = proxy.GetProperty(name)
        check(p is not None and p.GetPanelVisibility() == "advanced",
              "%s exposed, advanced (%s)" % (name, p.GetPanelVisibility() if p else None))
        check(display.GetPropertyValue(name) == value, "%s is %s by default (got %s)"
              % (name, value, display.GetPropertyValue(name)))
    check(mapper.GetAutoAdjustSampleDistances() == 1 and mapper.GetMaximumImageSampleDistance() == 10.0,
          "the mapper has VTK's defaults")
    display.MaximumImageSampleDistance = 6.0
    Render(view)
    check(mapper.GetMaximumImageSampleDistance() == 6.0, "Maximum Image Sample Distance reaches the mapper")

    mapper.CaptureVolumeImageOn()
    Render(view)
    still = volume_image(mapper)
    check(not mapper.GetLastRenderInteractive() and mapper.GetLastImageSampleDistance() == 1.0,
          "a still render: a still frame at distance 1")

    view.LODThreshold = 102400.0  # MB: never ParaView's stand-in
    view.SMProxy.InteractiveRender()
    distance = mapper.GetLastImageSampleDistance()
    check(mapper.GetLastRenderInteractive(), "InteractiveRender: an interactive frame for the mapper")
    check(1.0 <= distance <= 6.0, "InteractiveRender drawn at distance %.3f, within [1, 6]" % distance)
    display.UpdatePropertyInformation()
    check(abs(display.GetPropertyValue("LastImageSampleDistance") - distance) < 1e-6,
          "Last Image Sample Distance shows it (%s)" % display.GetPropertyValue("LastImageSampleDistance"))

    Render(view)
    again = volume_image(mapper)
    check(mapper.GetLastImageSampleDistance() == 1.0 and still is not None and again is not None and
          np.array_equal(still, again), "the still render after it is the first still image exactly")

    view.LODThreshold = 0.0  # every interactive render uses ParaView's stand-in
    Render(view)
    view.SMProxy.InteractiveRender()
    check(not mapper.GetLastRenderInteractive(),
          "LOD Threshold 0: ParaView's interactive render never calls the mapper")
    view.LODThreshold = 102400.0
    Render(view)
    view.SMProxy.InteractiveRender()
    check(mapper.GetLastRenderInteractive(), "LOD Threshold raised: the mapper draws the interactive render")

    display.AutoAdjustSampleDistances = 0
    display.ImageSampleDistance = 3.0
    Render(view)
    check(mapper.GetLastImageSampleDistance() == 3.0, "auto-adjustment off: a still render at 3")
    view.SMProxy.InteractiveRender()
    check(mapper.GetLastImageSampleDistance() == 3.0, "auto-adjustment off: an interactive render at 3")


LoadPlugin(args.plugin, remote=False, ns=globals())
main()
finish()
