"""Interactive frames: vtkPTVolumeMapper's image sample distance (AutoAdjustSampleDistances).

The paper's binary star (vtkPTBuiltInScene), 240 x 200, for both methods,
in a renderer whose viewport does not start at the window's corner. A frame
is interactive when the render window asks for a frame rate
(SetDesiredUpdateRate); a rate of 10^6 gives the volume a tiny allocated
render time (1 us), so that the mapper must raise its distance to the
maximum (4 here). Asserted, no timings:
(a) the interactive frame is drawn at distance 4 on the reduced grid
    ceil(W/4) x ceil(H/4), 16 times fewer pixels than the still frame
    (the pixel count of the float buffer, and of its pixels the volume
    covers: within 10% of the still image's count / 16); and it is the
    still image seen at a coarser grid: each reduced pixel against the
    mean of the still image's 2 x 2 pixels around its centre (the centre
    of a 4 x 4 block is the corner these four share), mean difference
    below 0.25/255 and 99% of the values within 2/255 (measured: classic
    0.03/255 and 0.52/255, max 1.56/255; exact 0.02/255 and 0.26/255, max
    0.87/255: the same picture, sampled coarser); the composited window's
    viewport differs from the still one by a mean below 1/255 (measured
    0.17/255 and 0.18/255: the scaling up blurs);
(b) the next still frame (rate 0.0001, an allocated time of 10^4 s) is
    drawn at distance 1 on the full grid, and its float image and its 8-bit
    window are exactly those of a mapper with AutoAdjustSampleDistances off;
    with it off, ImageSampleDistance alone decides (2 here, still or not);
(c) an opaque plane in front of the left part of the volume still hides it
    in the interactive frame, with the depth taken at the reduced
    resolution: every window pixel the plane covers is exactly what the
    plane alone gives (no volume composited over it, not even at its edge),
    while the volume is drawn beside it; and so does the still frame after
    it (the buffers' depth attachment follows their new size);
and the same reduced frame in a multisampled window (the depth is copied
at full size before it is reduced: a blit cannot scale a multisampled
buffer) draws the volume without an OpenGL error.
"""
import math
import sys

import numpy as np

import projectedtetra as pt
from projectedtetra.images import grab_rgb, to_numpy
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow,
                                         vtkVolume, vtkVolumeProperty)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)

WIDTH, HEIGHT = 300, 250
VIEWPORT = (0.2, 0.2, 1.0, 1.0)  # 240 x 200 pixels at (60, 50)
MAX_DISTANCE = 4.0
INTERACTIVE_RATE = 1.0e6  # frames per second asked for: 1 us allocated
STILL_RATE = 1.0e-4       # vtkRenderWindowInteractor's StillUpdateRate
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


class Scene:
    """The built-in scene in a renderer with an offset viewport, and an optional opaque plane."""

    def __init__(self, method, multisamples=0):
        source = pt.vtkPTBinaryStarSource()
        tets = pt.vtkPTTetrahedralize()
        tets.SetInputConnection(source.GetOutputPort())
        tets.Update()
        self.mesh = tets.GetOutput()
        self.mapper = pt.vtkPTVolumeMapper()
        self.mapper.SetInputData(self.mesh)
        self.mapper.SetMethod(method)
        self.mapper.SetMaximumImageSampleDistance(MAX_DISTANCE)
        prop = vtkVolumeProperty()
        pt.vtkPTBuiltInScene.ConfigureProperty(prop)
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(prop)
        self.renderer = vtkRenderer()
        self.background = [0.0, 0.0, 0.0]
        pt.vtkPTBuiltInScene.GetBackground(self.background)
        self.renderer.SetBackground(self.background)
        self.renderer.SetViewport(*VIEWPORT)
        self.renderer.AddVolume(self.volume)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(multisamples)
        self.window.SetSize(WIDTH, HEIGHT)
        self.window.AddRenderer(self.renderer)
        pt.vtkPTBuiltInScene.ConfigureCamera(self.renderer.GetActiveCamera(), self.mesh.GetBounds())
        self.plane = None

    def add_plane(self):
        """An opaque plane across the view, in front of the whole volume, covering the view's left
        part up to just left of its centre."""
        camera = self.renderer.GetActiveCamera()
        eye = np.array(camera.GetPosition())
        focus = np.array(camera.GetFocalPoint())
        forward = (focus - eye) / np.linalg.norm(focus - eye)
        up = np.array(camera.GetViewUp())
        up = up - forward * up.dot(forward)
        up /= np.linalg.norm(up)
        right = np.cross(forward, up)
        b = self.mesh.GetBounds()
        centre = np.array([(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2])
        radius = 0.5 * math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
        depth = forward.dot(centre - eye) - 1.05 * radius  # in front of the bounding sphere
        middle = eye + depth * forward - 0.05 * radius * right
        size = 10.0 * radius
        plane = vtkPlaneSource()
        plane.SetOrigin(*(middle - size * right - size * up))
        plane.SetPoint1(*middle - size * up)
        plane.SetPoint2(*(middle - size * right + size * up))
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(plane.GetOutputPort())
        self.plane = vtkActor()
        self.plane.SetMapper(mapper)
        self.plane.GetProperty().SetColor(0.2, 0.7, 0.3)
        self.plane.GetProperty().LightingOff()
        self.renderer.AddActor(self.plane)
        camera.SetClippingRange(0.5 * depth, forward.dot(centre - eye) + 2 * radius)

    def render(self, rate, capture=True):
        self.window.SetDesiredUpdateRate(rate)
        self.mapper.SetCaptureVolumeImage(capture)
        self.window.Render()
        rgb = grab_rgb(self.window)
        image = to_numpy(self.mapper.GetLastVolumeImage()) if capture else None
        return image, rgb


def block_centres(still, size):
    """The still float image (H x W x 4) at the centres of the reduced grid's pixels, as the mean
    of the 2 x 2 pixels around each centre (the distance is 4: centres fall on pixel corners)."""
    h, w = size[1], size[0]
    rows = np.arange(h) * 4 + 2  # row index of the pixel just past the centre
    cols = np.arange(w) * 4 + 2
    rows_lo = np.clip(rows - 1, 0, still.shape[0] - 1)
    rows_hi = np.clip(rows, 0, still.shape[0] - 1)
    cols_lo = np.clip(cols - 1, 0, still.shape[1] - 1)
    cols_hi = np.clip(cols, 0, still.shape[1] - 1)
    return 0.25 * (still[np.ix_(rows_lo, cols_lo)] + still[np.ix_(rows_lo, cols_hi)] +
                   still[np.ix_(rows_hi, cols_lo)] + still[np.ix_(rows_hi, cols_hi)])


def viewport_pixels(rgb):
    """The renderer's viewport of a window image (row 0 at the top)."""
    x0, y0 = int(VIEWPORT[0] * WIDTH), int(VIEWPORT[1] * HEIGHT)
    return rgb[: HEIGHT - y0, x0:]


def test_method(method):
    name = pt.vtkPTVolumeMapper.GetMethodName(method)
    print("--- %s" % name)
    full = (int(round((VIEWPORT[2] - VIEWPORT[0]) * WIDTH)), int(round((VIEWPORT[3] - VIEWPORT[1]) * HEIGHT)))

    # The reference: auto-adjustment off, distance 1.
    scene = Scene(method)
    scene.mapper.AutoAdjustSampleDistancesOff()
    normal, normal_rgb = scene.render(STILL_RATE)
    check(tuple(scene.mapper.GetLastImageSize()) == full and normal.shape[:2] == (full[1], full[0]),
          "%s: a still frame is %d x %d, the viewport's size" % (name, full[0], full[1]))

    # Auto-adjustment on (the default): still, interactive, still.
    scene = Scene(method)
    check(scene.mapper.GetAutoAdjustSampleDistances() == 1, "%s: AutoAdjustSampleDistances on by default"
          % name)
    still, still_rgb = scene.render(STILL_RATE)
    check(scene.mapper.GetLastImageSampleDistance() == 1.0 and not scene.mapper.GetLastRenderInteractive(),
          "%s: the first (still) frame is drawn at distance 1" % name)
    check(np.array_equal(still, normal), "%s: a still frame equals the frame with auto-adjustment off"
          % name)

    # (a) interactive: the distance rises to the maximum, a reduced grid.
    reduced, reduced_rgb = scene.render(INTERACTIVE_RATE)
    distance = scene.mapper.GetLastImageSampleDistance()
    size = tuple(scene.mapper.GetLastImageSize())
    want = tuple(int(math.ceil(n / MAX_DISTANCE)) for n in full)
    check(scene.mapper.GetLastRenderInteractive(), "%s: a rate of %g asks for an interactive frame"
          % (name, INTERACTIVE_RATE))
    check(scene.volume.GetAllocatedRenderTime() < 1e-5,
          "%s: the volume was allocated %.2g s" % (name, scene.volume.GetAllocatedRenderTime()))
    check(distance == MAX_DISTANCE, "%s: the distance rose to the maximum, %g (got %g)"
          % (name, MAX_DISTANCE, distance))
    check(size == want and reduced.shape[:2] == (want[1], want[0]),
          "%s: the reduced grid is %d x %d (got %s)" % (name, want[0], want[1], size))
    pixels_still, pixels_reduced = full[0] * full[1], size[0] * size[1]
    check(pixels_reduced * 16 == pixels_still, "%s: %d pixels filled instead of %d (1/16)"
          % (name, pixels_reduced, pixels_still))
    covered_still = int(np.count_nonzero(still[..., 3] > 0))
    covered_reduced = int(np.count_nonzero(reduced[..., 3] > 0))
    check(abs(covered_reduced * 16 - covered_still) <= 0.1 * covered_still,
          "%s: the volume covers %d reduced pixels against %d full ones (%.3f of 1/16)"
          % (name, covered_reduced, covered_still, covered_reduced * 16.0 / max(1, covered_still)))
    expected = block_centres(still, size)
    diff = np.abs(reduced - expected)
    mean, p99 = float(diff.mean()) * 255, float(np.percentile(diff, 99)) * 255
    print("      reduced against the still image at the coarse centres: mean %.3f/255, "
          "99%% %.2f/255, max %.2f/255" % (mean, p99, float(diff.max()) * 255))
    check(mean < 0.25 and p99 < 2.0, "%s: the reduced image is the still one on a coarser grid "
          "(mean %.3f/255 < 0.25, 99%% %.2f/255 < 2)" % (name, mean, p99))
    window_mean = float(np.abs(viewport_pixels(reduced_rgb).astype(float) -
                               viewport_pixels(still_rgb).astype(float)).mean())
    check(window_mean < 1.0, "%s: the scaled-up window is the still one, blurred (mean %.3f/255 < 1)"
          % (name, window_mean))

    # (b) the next still frame: distance 1, exactly the normal image.
    again, again_rgb = scene.render(STILL_RATE)
    check(scene.mapper.GetLastImageSampleDistance() == 1.0 and tuple(scene.mapper.GetLastImageSize()) == full,
          "%s: the next still frame is drawn at distance 1 on the full grid" % name)
    check(np.array_equal(again, normal), "%s: its float image equals auto-adjustment off's exactly" % name)
    check(np.array_equal(again_rgb, normal_rgb), "%s: its window equals auto-adjustment off's exactly"
          % name)

    # Auto-adjustment off: ImageSampleDistance decides, still or interactive.
    scene.mapper.AutoAdjustSampleDistancesOff()
    scene.mapper.SetImageSampleDistance(2.0)
    for rate in (STILL_RATE, INTERACTIVE_RATE):
        scene.render(rate, capture=False)
        check(scene.mapper.GetLastImageSampleDistance() == 2.0 and
              tuple(scene.mapper.GetLastImageSize()) == tuple((n + 1) // 2 for n in full),
              "%s: auto-adjustment off, rate %g: distance 2 as set" % (name, rate))

    # (c) an opaque plane in front of the volume's left part.
    scene = Scene(method)
    scene.add_plane()
    scene.volume.VisibilityOff()
    _, plane_rgb = scene.render(STILL_RATE, capture=False)
    scene.volume.VisibilityOn()
    scene.render(STILL_RATE, capture=False)  # the still frame's time seeds the interactive one
    _, occluded_rgb = scene.render(INTERACTIVE_RATE, capture=False)
    check(scene.mapper.GetLastImageSampleDistance() == MAX_DISTANCE,
          "%s: with the plane, the interactive frame is drawn at distance %g" % (name, MAX_DISTANCE))
    plane_mask = np.any(plane_rgb != np.round(np.asarray(scene.background) * 255).astype(np.uint8),
                        axis=2)
    check(plane_mask.mean() > 0.2, "%s: the plane covers %.0f%% of the window" % (name, 100 * plane_mask.mean()))
    over = int(np.count_nonzero(np.any(occluded_rgb[plane_mask] != plane_rgb[plane_mask], axis=1)))
    check(over == 0, "%s: no volume drawn over the opaque plane (%d of its %d pixels differ)"
          % (name, over, int(plane_mask.sum())))
    beside = int(np.count_nonzero(np.any(occluded_rgb[~plane_mask] != plane_rgb[~plane_mask], axis=1)))
    check(beside > 0.02 * plane_mask.size, "%s: the volume is drawn beside the plane (%d pixels)"
          % (name, beside))
    _, after_rgb = scene.render(STILL_RATE, capture=False)
    over = int(np.count_nonzero(np.any(after_rgb[plane_mask] != plane_rgb[plane_mask], axis=1)))
    check(scene.mapper.GetLastImageSampleDistance() == 1.0 and over == 0,
          "%s: the still frame after it: no volume over the plane (%d pixels differ)" % (name, over))

    # A multisampled window: the same reduced frame.
    scene = Scene(method, multisamples=4)
    scene.render(STILL_RATE, capture=False)
    _, rgb = scene.render(INTERACTIVE_RATE, capture=False)
    background = np.round(np.asarray(scene.background) * 255).astype(np.uint8)
    visible = int(np.count_nonzero(np.any(viewport_pixels(rgb) != background, axis=2)))
    check(scene.mapper.GetLastImageSampleDistance() == MAX_DISTANCE and visible > 0.05 * full[0] * full[1],
          "%s: multisampled window, reduced frame drawn (%d pixels not background)" % (name, visible))


def main():
    for method in (pt.vtkPTVolumeMapper.CLASSIC, pt.vtkPTVolumeMapper.EXACT):
        test_method(method)
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
