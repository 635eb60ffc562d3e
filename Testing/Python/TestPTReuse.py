"""Frames whose image cannot change: vtkPTVolumeMapper's ReuseUnchangedImages.

The paper's binary star (vtkPTBuiltInScene), 160 x 120, both methods. A
Render with nothing changed since the last frame drawn in full composites
that frame's float image again (GetLastImageReused, stage times 0) and the
window is, bit for bit, what a mapper with reuse off draws. Each change the
image depends on draws the frame again, and the window then equals a fresh
mapper's drawing of the changed scene: the camera (one degree of azimuth),
the transfer function, the volume property, the volume's matrix, the
input's scalars modified in place, a mapper setting, the lights, the
window's size; an opaque actor in the renderer (its depth may have
changed, so every frame with one is drawn); CaptureVolumeImage on (the
image is read back from a drawing); and, for the reused frame, another
renderer drawn over the first one in the same window (the overlay case
reuse is for).
"""
import sys

import numpy as np

import projectedtetra as pt
from projectedtetra.images import grab_rgb
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction, vtkUnstructuredGrid
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkLight, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkTextActor, vtkVolume,
                                         vtkVolumeProperty)
import vtkmodules.vtkRenderingFreeType  # noqa: F401 (vtkTextActor's factories)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)

WIDTH, HEIGHT = 160, 120
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def star():
    source = pt.vtkPTBinaryStarSource()
    tets = pt.vtkPTTetrahedralize()
    tets.SetInputConnection(source.GetOutputPort())
    tets.Update()
    mesh = vtkUnstructuredGrid()
    mesh.DeepCopy(tets.GetOutput())
    return mesh


class Scene:
    """The built-in scene in its own window; `reuse` sets the mapper's ReuseUnchangedImages."""

    def __init__(self, method, mesh, reuse):
        self.mesh = mesh
        self.mapper = pt.vtkPTVolumeMapper()
        self.mapper.SetInputData(mesh)
        self.mapper.SetMethod(method)
        self.mapper.SetReuseUnchangedImages(reuse)
        # Windows are compared bit for bit with a fresh mapper's, whose first
        # frame is drawn front to back (early ray termination's probe), while
        # a mapper's later frames of this scene, where nothing saturates, are
        # drawn back to front: the two orders round differently (up to 1/255
        # on some pixels), which is not what this test is about.
        self.mapper.EarlyRayTerminationOff()
        self.property = vtkVolumeProperty()
        pt.vtkPTBuiltInScene.ConfigureProperty(self.property)
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(self.property)
        self.renderer = vtkRenderer()
        background = [0.0, 0.0, 0.0]
        pt.vtkPTBuiltInScene.GetBackground(background)
        self.renderer.SetBackground(background)
        self.renderer.AddVolume(self.volume)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(WIDTH, HEIGHT)
        self.window.AddRenderer(self.renderer)
        pt.vtkPTBuiltInScene.ConfigureCamera(self.renderer.GetActiveCamera(), mesh.GetBounds())
        self.lights = []        # scene lights (automatic light creation off while any)
        self.extra_actors = []  # opaque actors beside the volume

    def render(self):
        self.window.Render()
        return grab_rgb(self.window)


def copy_camera(src, dst):
    dst.SetPosition(src.GetPosition())
    dst.SetFocalPoint(src.GetFocalPoint())
    dst.SetViewUp(src.GetViewUp())
    dst.SetViewAngle(src.GetViewAngle())
    dst.SetClippingRange(src.GetClippingRange())


def fresh_image(method, scene):
    """What a mapper with reuse off draws for the scene as it is now (camera, property, matrix,
    lights, size, mapper settings copied)."""
    fresh = Scene(method, scene.mesh, reuse=False)
    # Copies of what the checks change (vtkVolumeProperty::DeepCopy shares
    # the transfer functions, and reading the source's gray function makes one).
    color = vtkColorTransferFunction()
    color.DeepCopy(scene.property.GetRGBTransferFunction())
    opacity = vtkPiecewiseFunction()
    opacity.DeepCopy(scene.property.GetScalarOpacity())
    fresh.property.SetColor(color)
    fresh.property.SetScalarOpacity(opacity)
    fresh.property.SetScalarOpacityUnitDistance(scene.property.GetScalarOpacityUnitDistance())
    fresh.property.SetShade(scene.property.GetShade())
    fresh.volume.SetUserMatrix(scene.volume.GetUserMatrix())
    fresh.mapper.SetIntegrationForm(scene.mapper.GetIntegrationForm())
    fresh.window.SetSize(scene.window.GetSize())
    copy_camera(scene.renderer.GetActiveCamera(), fresh.renderer.GetActiveCamera())
    if scene.lights:
        fresh.renderer.SetAutomaticLightCreation(0)
        for light in scene.lights:
            fresh.renderer.AddLight(light)
    for actor in scene.extra_actors:
        fresh.renderer.AddActor(actor)
    return fresh.render()


def expect(method, scene, reused, what):
    """Renders scene; checks GetLastImageReused and that the window equals a fresh mapper's."""
    rgb = scene.render()
    m = scene.mapper
    check(bool(m.GetLastImageReused()) == reused,
          "%s %s: %s" % (method, what, "reused" if reused else "drawn again"))
    if reused:
        check(m.GetLastSortTime() == 0 and m.GetLastDecomposeTime() == 0 and m.GetLastDrawTime() == 0,
              "%s %s: stage times 0" % (method, what))
    want = fresh_image(method, scene)
    diff = int(np.abs(rgb.astype(int) - want.astype(int)).max())
    check(diff == 0, "%s %s: window equals a fresh mapper's (max difference %d/255)"
          % (method, what, diff))
    check(rgb.astype(int).sum() > 0, "%s %s: the window is not blank" % (method, what))
    return rgb


def run(method):
    mesh = star()
    scene = Scene(method, mesh, reuse=True)
    check(scene.mapper.GetReuseUnchangedImages(), "%s: reuse is on by default" % method)
    first = scene.render()
    check(not scene.mapper.GetLastImageReused(), "%s: the first frame is drawn" % method)
    expect(method, scene, True, "nothing changed")
    expect(method, scene, True, "nothing changed, again")

    # Another renderer on top, redrawn with new text each frame: the volume is reused.
    overlay = vtkRenderer()
    overlay.SetLayer(1)
    overlay.InteractiveOff()
    text = vtkTextActor()
    text.SetInput("frame 1")
    overlay.AddActor2D(text)
    scene.window.SetNumberOfLayers(2)
    scene.window.AddRenderer(overlay)
    scene.render()
    text.SetInput("frame 2")
    scene.render()
    check(scene.mapper.GetLastImageReused(), "%s: an overlay's new text: reused" % method)
    scene.window.RemoveRenderer(overlay)
    scene.window.SetNumberOfLayers(1)

    camera = scene.renderer.GetActiveCamera()
    camera.Azimuth(1.0)
    moved = expect(method, scene, False, "camera turned 1 degree")
    check(int(np.abs(moved.astype(int) - first.astype(int)).max()) > 0,
          "%s: the turned camera's image differs" % method)
    expect(method, scene, True, "after the turn, nothing changed")
    # The same camera set again (values unchanged, modification time new): still reused.
    camera.SetPosition(camera.GetPosition())
    camera.Modified()
    expect(method, scene, True, "the camera set to the same values")

    opacity = scene.property.GetScalarOpacity()
    opacity.AddPoint(0.5, 0.9)
    expect(method, scene, False, "transfer function changed")
    scene.property.SetScalarOpacityUnitDistance(0.5 * scene.property.GetScalarOpacityUnitDistance())
    expect(method, scene, False, "unit distance changed")

    transform = vtkTransform()
    transform.Translate(0.02, 0.0, 0.0)
    scene.volume.SetUserMatrix(transform.GetMatrix())
    expect(method, scene, False, "volume moved")

    scalars = mesh.GetPointData().GetScalars()
    for i in range(0, scalars.GetNumberOfTuples(), 7):
        scalars.SetTuple1(i, 0.5 * scalars.GetTuple1(i))
    scalars.Modified()
    expect(method, scene, False, "scalars modified in place")

    scene.mapper.SetIntegrationForm(1 - scene.mapper.GetIntegrationForm())
    expect(method, scene, False, "a mapper setting changed")

    scene.window.SetSize(WIDTH + 20, HEIGHT)
    expect(method, scene, False, "window resized")
    expect(method, scene, True, "after the resize, nothing changed")

    scene.mapper.SetCaptureVolumeImage(True)
    scene.render()
    check(not scene.mapper.GetLastImageReused() and
          scene.mapper.GetLastVolumeImage().GetNumberOfPoints() > 0,
          "%s: CaptureVolumeImage on: drawn, and the image captured" % method)
    scene.render()
    check(not scene.mapper.GetLastImageReused(), "%s: CaptureVolumeImage on: drawn again" % method)
    scene.mapper.SetCaptureVolumeImage(False)

    # Lights: shading on, then a light moved.
    scene.property.ShadeOn()
    scene.renderer.SetAutomaticLightCreation(0)
    scene.renderer.RemoveAllLights()  # the headlight made automatically
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(1, 1, 1)
    light.SetFocalPoint(0, 0, 0)
    scene.renderer.AddLight(light)
    scene.lights = [light]
    expect(method, scene, False, "shading on, a scene light")
    expect(method, scene, True, "shaded, nothing changed")
    light.SetPosition(-1, 1, 1)
    expect(method, scene, False, "the light moved")
    scene.property.ShadeOff()
    scene.renderer.RemoveAllLights()
    scene.renderer.SetAutomaticLightCreation(1)
    scene.lights = []
    scene.render()

    # An opaque sphere in the renderer: every frame is drawn.
    sphere = vtkSphereSource()
    b = mesh.GetBounds()
    sphere.SetCenter((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2)
    sphere.SetRadius(0.1 * (b[1] - b[0]))
    sphere_mapper = vtkPolyDataMapper()
    sphere_mapper.SetInputConnection(sphere.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(sphere_mapper)
    scene.renderer.AddActor(actor)
    scene.extra_actors = [actor]
    expect(method, scene, False, "an opaque actor added")
    expect(method, scene, False, "with an opaque actor, nothing changed")

    # Reuse off: every frame is drawn.
    scene.renderer.RemoveActor(actor)
    scene.extra_actors = []
    scene.mapper.SetReuseUnchangedImages(False)
    scene.render()
    expect(method, scene, False, "reuse off, nothing changed")


for method in (0, 1):
    run(method)
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
