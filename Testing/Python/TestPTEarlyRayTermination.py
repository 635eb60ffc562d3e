"""Early ray termination: the exact method front to back, saturated pixels skipped.

vtkPTVolumeMapper's EarlyRayTermination (on by default) draws the exact
method's cell order front to back and discards, before its integral, each
fragment of a pixel whose opacity is already at least 1 - 2^-14. The paper's
binary star (vtkPTBuiltInScene), 256 x 256, its opacity unit distance
divided by DENSITY so that most of its pixels saturate; MPVO order (the star
is convex). Asserted where the context has framebuffer fetch (elsewhere the
mapper draws back to front, which is asserted instead):
  - on: the frame is drawn front to back (GetLastFrontToBack) and skips
    fragments (GetNumberOfSaturatedFragments > 0); off: neither;
  - the float images (CaptureVolumeImage) on and off differ by at most
    1 - SaturatedAlpha = 2^-14 per channel, plus float rounding (2^-16):
    what the skipped fragments could have added;
  - the reference (vtkPTReferenceRenderer, exact) and the mapper's 8-bit
    windows on and off: largest error at most 1/255;
  - the classic method and the order-independent A-buffer draw as they
    did: back to front, nothing skipped;
  - the built-in density (nothing saturates): its first frame is drawn
    front to back, skipping nothing, so the next is drawn back to front;
    the dense star's next frame is front to back again.
Its interplay with automatic ordering's check on non-convex meshes is
asserted by TestPTVerifiedOrder.py (opaque views).
"""
import sys

import numpy as np

import projectedtetra as pt
from projectedtetra.images import grab_rgb, reference_rgba, to_numpy
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume, vtkVolumeProperty
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)

M = pt.vtkPTVolumeMapper
SIZE = 256
DENSITY = 100.0
SATURATION_BOUND = 2.0 ** -14 + 2.0 ** -16
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


class Scene:
    """The built-in scene, its unit distance divided by density, in one window."""

    def __init__(self, mesh, density):
        self.mesh = mesh
        self.property = vtkVolumeProperty()
        pt.vtkPTBuiltInScene.ConfigureProperty(self.property)
        self.property.SetScalarOpacityUnitDistance(self.property.GetScalarOpacityUnitDistance() / density)
        self.renderer = vtkRenderer()
        background = [0.0, 0.0, 0.0]
        pt.vtkPTBuiltInScene.GetBackground(background)
        self.renderer.SetBackground(*background)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(SIZE, SIZE)
        self.window.AddRenderer(self.renderer)
        pt.vtkPTBuiltInScene.ConfigureCamera(self.renderer.GetActiveCamera(), mesh.GetBounds())
        self.renderer.ResetCameraClippingRange()

    def show(self, method, ordering, termination):
        """A new mapper with these settings, its volume the renderer's only prop."""
        mapper = M()
        mapper.SetInputData(self.mesh)
        mapper.SetMethod(method)
        mapper.SetOrdering(ordering)
        mapper.SetEarlyRayTermination(termination)
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(self.property)
        self.renderer.RemoveAllViewProps()
        self.renderer.AddVolume(volume)
        return mapper

    def render(self, method, ordering, termination):
        """(float image, 8-bit window, mapper) of one frame."""
        mapper = self.show(method, ordering, termination)
        mapper.CaptureVolumeImageOn()
        self.window.Render()
        image = to_numpy(mapper.GetLastVolumeImage()).astype(np.float64)
        window = grab_rgb(self.window).astype(np.int32)
        self.renderer.RemoveAllViewProps()
        return image, window, mapper

    def two_frames(self):
        """Whether each of two frames of one exact mapper (MPVO order) was drawn front to back."""
        mapper = self.show(M.EXACT, M.ORDERING_MPVO, True)
        drawn = []
        for _ in range(2):
            self.renderer.GetActiveCamera().Azimuth(1.0)
            self.window.Render()
            drawn.append(mapper.GetLastFrontToBack())
        self.renderer.RemoveAllViewProps()
        return drawn

    def reference(self):
        """The exact CPU image of the same view, 8-bit as the window shows it."""
        ref = pt.vtkPTReferenceRenderer()
        ref.SetInputData(self.mesh)
        ref.SetVolumeProperty(self.property)
        ref.SetCamera(self.renderer.GetActiveCamera())
        ref.SetSize(SIZE, SIZE)
        ref.SetBackground(self.renderer.GetBackground())
        if ref.Render() != 1:
            return None
        return np.rint(255.0 * np.clip(reference_rgba(ref)[..., :3], 0.0, 1.0)).astype(np.int32)


def main():
    mesh = pt.vtkPTBuiltInScene.NewMesh()
    dense = Scene(mesh, DENSITY)
    on, on_window, mapper = dense.render(M.EXACT, M.ORDERING_MPVO, True)
    supported = mapper.GetLastFrontToBack()
    skipped = mapper.GetNumberOfSaturatedFragments()
    alpha = on[..., 3]
    saturated = np.mean(alpha[alpha > 0] >= 1.0 - 2.0 ** -14)
    print("      dense star: front to back %s, %d fragments skipped, %.0f%% of covered pixels saturated"
          % (supported, skipped, 100 * saturated))
    off, off_window, off_mapper = dense.render(M.EXACT, M.ORDERING_MPVO, False)
    check(not off_mapper.GetLastFrontToBack() and off_mapper.GetNumberOfSaturatedFragments() == 0,
          "off: drawn back to front, nothing skipped")
    if supported:
        check(skipped > 0, "on: saturated fragments skipped (%d)" % skipped)
        check(saturated > 0.5, "the dense star saturates most of its pixels (%.0f%%)" % (100 * saturated))
    else:
        print("      this context has no framebuffer fetch: drawn back to front, nothing skipped")
        check(skipped == 0, "unsupported: nothing skipped")
    difference = np.abs(on - off).max()
    check(difference <= SATURATION_BOUND,
          "on and off: float images within 2^-14 (+ rounding): %.3g = %.3f/255" % (difference, 255 * difference))
    reference = dense.reference()
    check(reference is not None, "the reference renders")
    for name, window in (("on", on_window), ("off", off_window)):
        error = np.abs(window - reference).max() if reference is not None else 255
        check(error <= 1, "%s: the window within 1/255 of the exact reference (%d/255)" % (name, error))

    for method, ordering, name in ((M.CLASSIC, M.ORDERING_MPVO, "classic"),
                                   (M.EXACT, M.ORDERING_ORDER_INDEPENDENT, "the A-buffer")):
        _, _, other = dense.render(method, ordering, True)
        check(not other.GetLastFrontToBack() and other.GetNumberOfSaturatedFragments() == 0,
              "%s: drawn as before, nothing skipped" % name)

    plain = Scene(mesh, 1.0)
    _, _, light = plain.render(M.EXACT, M.ORDERING_MPVO, True)
    print("      built-in density: front to back %s, %d fragments skipped"
          % (light.GetLastFrontToBack(), light.GetNumberOfSaturatedFragments()))
    check(light.GetLastFrontToBack() == supported, "the built-in density: drawn front to back where supported")
    # Where front to back did not pay (fewer fragments skipped than
    # triangles drawn), the next frames are drawn back to front; where it
    # did, front to back again.
    for name, scene, pays in (("the built-in density", plain, False), ("the dense star", dense, True)):
        first, second = scene.two_frames()
        check(first == supported and second == (supported and pays),
              "%s: first frame drawn front to back, the next %s" % (
                  name, "front to back" if supported and pays else "back to front"))
    for scene in (dense, plain):
        scene.window.Finalize()

    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
