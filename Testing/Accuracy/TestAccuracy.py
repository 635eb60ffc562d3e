#!/usr/bin/env python3
"""Accuracy of the mapper's methods against the exact CPU reference, one scene per test.

usage: TestAccuracy.py --output-dir DIR [--data-dir DIR] [--size W H] SCENE

Every scene is rendered, same size, camera (clipping range fixed once, reset
to the data's bounds as VTK's renderer does) and background, by
  - vtkPTVolumeMapper's EXACT method with its default ordering, automatic:
    MPVO (an exact visibility order) for convex meshes; for non-convex ones
    MPVO checked per pixel, the order-independent A-buffer where the check
    fails (no cell order need be right there); and, printed
    only, with each ordering forced (centroid, mpvo, order-independent),
  - vtkPTVolumeMapper's CLASSIC method (the 1990 paper, default ordering),
  - VTK's own vtkOpenGLProjectedTetrahedraMapper,
  - vtkPTReferenceRenderer, the exact image of README.md's "Scene files": with opacity
    model "vtk" for our methods, and "linear-tau" for VTK's mapper, which is
    what VTK's unstructured-grid mappers compute (README.md, "the exact image").
Opaque props (the embedded sphere) are drawn by VTK; the reference gets
their colour and depth as its opaque layer (rendered alone, no volume).

Metrics on the 8-bit RGB images composited over the background (values / 255
in [0, 1]; the reference rounded to 8 bits like the window): RMSE, PSNR
(peak 1) and the largest per-pixel, per-channel error. Asserted for EXACT:
PSNR >= 50 dB and largest error < 2/255. For CLASSIC and VTK's mapper the
metrics are printed, and only checked to be finite. For our mapper's methods
the same metrics in float too ("float" in the printed line and the json):
the mapper's own float image of the volume (CaptureVolumeImage,
GetLastVolumeImage) composited in float over the background (over the opaque
layer's colour where there are opaque actors, as the window does), against
the reference's float RGB, unrounded; the 8-bit window cannot show errors
below 1/255, this can. Asserted for EXACT: largest float error < 0.5/255.
(The capture adds its readback to the mapper's render time printed.)
Every image, and |error| x 10 of each method, is written to DIR/SCENE/ for
inspection; one line "ACCURACY {json}" per scene summarizes the numbers.

Scenes: builtin, builtin_dense (unit distance / 10: ten times the
extinction, the transfer function's shape unchanged), builtin_diverging (its
colours in the Diverging colour space, ParaView's default), builtin_offset
(scalars and transfer function mapped to 1e4 + 1e-3 s), builtin_huge and
builtin_tiny (mapped to 1e300 s and 1e-300 s), builtin_opaque_unit (unit
distance 1e-300), builtin_opacity_one
(a transfer function that reaches opacity 1 and holds it), builtin_inside (camera
inside the mesh), builtin_wide (60-degree perspective close up), builtin_far
(the built-in view from 1e6 times farther, the view angle narrowed to frame it the same),
builtin_clipped (both clipping planes through the mesh), builtin_wide_clipping
(clipping range [1e-300, 1e300]),
boundary_layer (a box with one layer of cells 1/1000 of the domain thick,
the scalar varying across it), opaque_sphere (a vtkSphereSource actor in the
built-in scene), grid_bars (the built-in scene with the mapper's grid bars,
SetGridBars; the reference's opaque layer and VTK's mapper get the same bars,
vtkPTGridBarsSource, as an actor), and on PT_DATA_DIR: bluntfin, comb, spx,
fertility, fertility_grid_bars (skip, status 125, when the file is absent).

Run with the system Python (/usr/bin/python3, which sees vtkmodules) with
PYTHONPATH = the build's lib/python3/site-packages, under a display (Xvfb).
Exit status: 0 pass, 1 fail, 125 skip.
"""
import argparse
import json
import math
import os
import sys
import time

import numpy as np

SKIP = 125
# The thresholds for the exact method. Not to be loosened.
EXACT_MIN_PSNR = 50.0
EXACT_MAX_ERROR = 2.0 / 255.0
# The exact method's float image (composited in float) against the reference,
# unrounded. Measured on llvmpipe (Mesa 22.3.6) at the sizes here, largest
# error: boundary_layer 9.4e-4 (its 1/1000-thick cells in float32), every
# other scene 1.7e-4 or less (fertility 1.7e-4, spx 1.6e-4, comb 8.8e-5,
# bluntfin 4.1e-5, the built-in scenes 3.2e-5 and less, opaque_sphere
# 1.7e-5). Half an 8-bit step bounds them all with a factor 2 to spare: the
# float image is within rounding of the exact one everywhere, which the
# 8-bit assertion above cannot see.
EXACT_FLOAT_MAX_ERROR = 0.5 / 255.0


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def finish(failures):
    """The exit code of a script that collects its failures: each printed, 1 if any, else
    PASS and 0."""
    for f in failures:
        print("FAIL: " + f)
    if failures:
        return 1
    print("PASS")
    return 0


# VTK imports after the argument parsing (so that --help needs no VTK).
pt = None
vtk = None


def import_vtk():
    global pt, vtk
    import types

    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factory overrides)
    import vtkmodules.vtkRenderingVolumeOpenGL2 as volume_gl
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkRectilinearGrid, vtkUnstructuredGrid
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    from vtkmodules.vtkRenderingCore import (vtkActor, vtkCamera, vtkPolyDataMapper,
                                             vtkRenderWindow, vtkRenderer, vtkVolume,
                                             vtkVolumeProperty)

    try:
        import projectedtetra
        import projectedtetra.compare  # noqa: F401 (pt.compare: metrics, 8-bit, compositing)
        import projectedtetra.images  # noqa: F401 (pt.images: windows, PNGs, the reference)
        import projectedtetra.scene  # noqa: F401 (pt.scene: transfer functions, meshes)
    except ImportError as e:
        fail("cannot import projectedtetra (%s); PYTHONPATH=%s"
             % (e, os.environ.get("PYTHONPATH", "")))
    pt = projectedtetra
    vtk = types.SimpleNamespace(**{k: v for k, v in locals().items() if k not in ("types",)})
    vtk.vtkOpenGLProjectedTetrahedraMapper = volume_gl.vtkOpenGLProjectedTetrahedraMapper


# --- scenes -----------------------------------------------------------------

class Scene:
    """A mesh with point scalars, a transfer function, a camera, a background."""

    def __init__(self, name, mesh, array, prop, background, size, convex):
        self.name = name
        self.mesh = mesh          # vtkUnstructuredGrid of tetrahedra
        self.array = array        # point array rendered (also the active scalars)
        self.prop = prop          # vtkVolumeProperty, opacity model "vtk"
        self.background = background
        self.size = size
        self.convex = convex      # convex union (what automatic ordering should find)
        self.camera = vtk.vtkCamera()
        self.actors = []          # opaque props drawn by VTK
        # (N, width, colour): our mappers draw the grid bars themselves
        # (SetGridBars) and get no bar actor; the others, and the
        # reference's opaque layer, get the same bars as an actor (self.actors).
        self.grid_bars = None
        self.notes = []

    def reset_clipping_range(self):
        """The clipping range VTK's renderer gives this camera for the volume and the actors."""
        renderer, window = self.renderer_with_props()
        renderer.ResetCameraClippingRange()
        window.Finalize()

    def reset_camera(self, azimuth, elevation, zoom=1.0):
        """Looks down -z, turned by azimuth and elevation, then ResetCamera on the props."""
        cam = self.camera
        cam.SetFocalPoint(0, 0, 0)
        cam.SetPosition(0, 0, 1)
        cam.SetViewUp(0, 1, 0)
        cam.SetViewAngle(30)
        cam.Azimuth(azimuth)
        cam.Elevation(elevation)
        cam.OrthogonalizeViewUp()
        renderer, window = self.renderer_with_props()
        renderer.ResetCamera()
        cam.Zoom(zoom)
        renderer.ResetCameraClippingRange()
        window.Finalize()

    def renderer_with_props(self):
        """A renderer (in a window, never drawn) holding the volume and the actors."""
        mapper = pt.vtkPTVolumeMapper()
        mapper.SetInputData(self.mesh)
        volume = vtk.vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(self.prop)
        renderer = vtk.vtkRenderer()
        renderer.AddVolume(volume)
        for actor in self.actors:
            renderer.AddActor(actor)
        renderer.SetActiveCamera(self.camera)
        window = vtk.vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.AddRenderer(renderer)
        return renderer, window


def make_property(colors, opacities, unit_distance):
    """The volume property of tf.json's color, opacity and unit_distance (clamped, RGB)."""
    return pt.scene.property_from_tf(
        {"color": colors, "opacity": opacities, "unit_distance": unit_distance})


def builtin_scene(name, size=(256, 256)):
    mesh = pt.vtkPTBuiltInScene.NewMesh()
    mesh.GetPointData().SetActiveScalars("density")
    prop = vtk.vtkVolumeProperty()
    pt.vtkPTBuiltInScene.ConfigureProperty(prop)
    background = [0.0, 0.0, 0.0]
    pt.vtkPTBuiltInScene.GetBackground(background)
    scene = Scene(name, mesh, "density", prop, background, size, convex=True)
    pt.vtkPTBuiltInScene.ConfigureCamera(scene.camera, mesh.GetBounds())
    return scene


def scene_builtin(args):
    return builtin_scene("builtin")


def scene_builtin_diverging(args):
    # The built-in scene's colour nodes interpolated in the Diverging colour
    # space, as ParaView's default map is: the reference samples it to 4096
    # nodes; the exact method fits those within 1/1024 (ptExactPass).
    scene = builtin_scene("builtin_diverging")
    scene.prop.GetRGBTransferFunction(0).SetColorSpaceToDiverging()
    scene.notes.append("colour function in the Diverging colour space (sampled)")
    return scene


def builtin_scene_mapped(name, offset, scale):
    """The built-in scene with scalars s' = offset + scale s and the transfer function's nodes
    mapped the same way: the exact image is the built-in scene's."""
    scene = builtin_scene(name)
    density = scene.mesh.GetPointData().GetArray("density")
    values = vtk.vtk_to_numpy(density).astype(np.float64)
    shifted = vtk.numpy_to_vtk(offset + scale * values, deep=1)
    shifted.SetName("density")
    mesh = vtk.vtkUnstructuredGrid()
    mesh.ShallowCopy(scene.mesh)
    mesh.GetPointData().RemoveArray("density")
    mesh.GetPointData().SetScalars(shifted)
    scene.mesh = mesh

    def take_nodes(function, width):
        """The function's nodes (x first, then its values), and the function emptied."""
        nodes = []
        for i in range(function.GetSize()):
            node = [0.0] * width
            function.GetNodeValue(i, node)
            nodes.append(node)
        function.RemoveAllPoints()
        return nodes

    color = scene.prop.GetRGBTransferFunction(0)
    for x, *rgb_mid_sharp in take_nodes(color, 6):
        color.AddRGBPoint(offset + scale * x, *rgb_mid_sharp)
    opacity = scene.prop.GetScalarOpacity(0)
    for x, *a_mid_sharp in take_nodes(opacity, 4):
        opacity.AddPoint(offset + scale * x, *a_mid_sharp)
    scene.notes.append("scalars and transfer function nodes mapped to %g + %g s" % (offset, scale))
    return scene


def scene_builtin_offset(args):
    # Scalars with a large offset, as temperatures in kelvin or pressures
    # are: s' = 1e4 + 1e-3 s. In single precision 1e4 keeps about 1e-3 of
    # resolution: the GPU must see the scalars about a nearby origin.
    return builtin_scene_mapped("builtin_offset", 1.0e4, 1.0e-3)


def scene_builtin_huge(args):
    # Scalars near 1e300 and 1e-300, beyond single precision's range at both
    # ends: the GPU must see them scaled, not only shifted.
    return builtin_scene_mapped("builtin_huge", 0.0, 1.0e300)


def scene_builtin_tiny(args):
    return builtin_scene_mapped("builtin_tiny", 0.0, 1.0e-300)


def scene_builtin_opaque_unit(args):
    # A unit distance of 1e-300: extinction beyond single precision's range,
    # every visible opacity opaque at once; the image is the first surface
    # of nonzero opacity.
    scene = builtin_scene("builtin_opaque_unit")
    scene.prop.SetScalarOpacityUnitDistance(1.0e-300)
    scene.notes.append("unit distance %g" % scene.prop.GetScalarOpacityUnitDistance())
    return scene


def scene_builtin_wide_clipping(args):
    # The clipping range [1e-300, 1e300] around the built-in view.
    scene = builtin_scene("builtin_wide_clipping")
    scene.camera.SetClippingRange(1.0e-300, 1.0e300)
    scene.notes.append("clipping range %s" % (scene.camera.GetClippingRange(),))
    return scene


def scene_builtin_clipped(args):
    # Both clipping planes through the mesh: the segments end at them.
    scene = builtin_scene("builtin_clipped")
    cam = scene.camera
    near, far = cam.GetClippingRange()
    distance = cam.GetDistance()
    cam.SetClippingRange(distance - 0.5, distance + 0.4)
    scene.notes.append("clipping range %s (reset: %s)" % (cam.GetClippingRange(), (near, far)))
    return scene


def scene_builtin_dense(args):
    # Ten times the extinction: the unit distance divided by 10, which scales
    # tau = -ln(1 - a)/d by exactly 10 and keeps the transfer function's
    # shape (multiplying the opacities by 10 would clamp most of them at 1).
    scene = builtin_scene("builtin_dense")
    d = scene.prop.GetScalarOpacityUnitDistance()
    scene.prop.SetScalarOpacityUnitDistance(d / 10.0)
    scene.notes.append("unit distance %g -> %g (10x the extinction)" % (d, d / 10.0))
    return scene


def scene_builtin_opacity_one(args):
    # Opacity 1 reached between control points and held: infinite extinction
    # under VTK's model, which the reference clamps at 1 - 1e-6 (splitting
    # the segment where the opacity crosses that level); the exact method
    # must do the same, not treat the extinction as linear there.
    scene = builtin_scene("builtin_opacity_one")
    f = scene.prop.GetScalarOpacity()
    f.RemoveAllPoints()
    for s, a in [(0.0, 0.0), (0.02, 0.0), (0.08, 0.1), (0.3, 0.6), (0.6, 1.0), (1.0, 1.0)]:
        f.AddPoint(s, a)
    scene.notes.append("opacity 0.6 at 0.3 to 1 at 0.6 and above")
    return scene


def scene_builtin_inside(args):
    scene = builtin_scene("builtin_inside")
    cam = scene.camera
    # In the orbital plane between the lobes, inside the faint envelope,
    # looking at the lobe at (0.4, 0.15, 0).
    cam.SetPosition(-0.15, -0.55, 0.12)
    cam.SetFocalPoint(0.4, 0.15, 0.0)
    cam.SetViewUp(0, 0, 1)
    cam.SetViewAngle(60.0)
    scene.reset_clipping_range()
    near, far = cam.GetClippingRange()
    scene.notes.append("camera inside the mesh, clipping range [%g, %g]" % (near, far))
    return scene


def scene_builtin_wide(args):
    scene = builtin_scene("builtin_wide")
    cam = scene.camera
    # The built-in view direction, 1.8 from the centre (the bounding sphere's
    # radius is 1.48, so the eye is outside the mesh), 60-degree view angle:
    # the mesh overfills the image.
    direction = np.array([0.45, -0.75, 0.55])
    direction /= np.linalg.norm(direction)
    cam.SetFocalPoint(0, 0, 0)
    cam.SetPosition(*(1.8 * direction))
    cam.SetViewUp(0, 0, 1)
    cam.SetViewAngle(60.0)
    scene.reset_clipping_range()
    return scene


def scene_builtin_far(args):
    """The built-in view from a million times farther, zoomed to the same framing."""
    scene = builtin_scene("builtin_far")
    cam = scene.camera
    position = np.array(cam.GetPosition())
    focal = np.array(cam.GetFocalPoint())
    distance = np.linalg.norm(position - focal)
    far = 1.0e6
    angle = math.degrees(2.0 * math.atan(math.tan(math.radians(cam.GetViewAngle() / 2.0))
                                         * distance / far))
    cam.SetPosition(*(focal + (position - focal) * (far / distance)))
    cam.SetViewAngle(angle)
    scene.reset_clipping_range()
    return scene


def boundary_layer_mesh():
    """[0, 1]^3 in 10 x 10 x 11 hexahedra (5 tetrahedra each), layer z in [0.6, 0.601]."""
    xs = np.linspace(0.0, 1.0, 11)
    zs = np.array([0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.601, 0.7, 0.8, 0.9, 1.0])
    grid = vtk.vtkRectilinearGrid()
    grid.SetDimensions(len(xs), len(xs), len(zs))
    grid.SetXCoordinates(vtk.numpy_to_vtk(xs.copy(), deep=1))
    grid.SetYCoordinates(vtk.numpy_to_vtk(xs.copy(), deep=1))
    grid.SetZCoordinates(vtk.numpy_to_vtk(zs.copy(), deep=1))
    # Below the layer the scalar varies slowly in x, above it in y; across
    # the layer it jumps from 0.15 .. 0.33 to 0.65 .. 0.9, through the
    # transfer function's nearly opaque band [0.38, 0.56]: the layer is a
    # sheet in a faint fog, its colour and opacity varying with x and y.
    z, y, x = np.meshgrid(zs, xs, xs, indexing="ij")
    below = 0.15 + 0.15 * x + 0.05 * z
    above = 0.65 + 0.25 * y - 0.05 * (z - 0.601)
    s = np.where(z <= 0.6, below, above).ravel()
    array = vtk.numpy_to_vtk(s, deep=1)
    array.SetName("s")
    grid.GetPointData().SetScalars(array)
    mesh = pt.scene.tetrahedra(grid)
    mesh.GetPointData().SetActiveScalars("s")
    return mesh


def scene_boundary_layer(args):
    mesh = boundary_layer_mesh()
    prop = make_property(
        [(0.0, 0.05, 0.1, 0.5), (0.3, 0.1, 0.5, 1.0), (0.42, 1.0, 0.9, 0.2), (0.5, 1.0, 0.4, 0.1),
         (0.6, 0.9, 0.1, 0.3), (1.0, 1.0, 1.0, 1.0)],
        [(0.0, 0.0), (0.15, 0.002), (0.3, 0.004), (0.38, 0.98), (0.5, 0.995), (0.56, 0.9),
         (0.62, 0.004), (1.0, 0.006)],
        0.005)
    scene = Scene("boundary_layer", mesh, "s", prop, [0.0, 0.0, 0.0], (256, 256), convex=True)
    # From 20 degrees above the layer's plane: the rays cross the layer over
    # about 3e-3, i.e. through a few of its thin cells.
    cam = scene.camera
    cam.SetFocalPoint(0.5, 0.5, 0.5)
    cam.SetPosition(0.5 + 0.8, 0.5 - 0.9, 0.5 + 0.44)
    cam.SetViewUp(0, 0, 1)
    cam.SetViewAngle(30)
    renderer, window = scene.renderer_with_props()
    renderer.ResetCamera()
    window.Finalize()
    scene.notes.append("layer z in [0.6, 0.601]: thickness 1e-3 of the domain")
    return scene


def scene_opaque_sphere(args):
    scene = builtin_scene("opaque_sphere")
    sphere = vtk.vtkSphereSource()
    sphere.SetCenter(0.05, 0.0, 0.0)
    sphere.SetRadius(0.3)
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(32)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(sphere.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.75, 0.8, 0.7)
    scene.actors.append(actor)
    scene.reset_clipping_range()
    return scene


def add_grid_bars(scene, planes, width=0.005, color=(1.0, 1.0, 0.6)):
    """The mapper's grid bars (SetGridBars) for our methods; for the reference's opaque layer
    and VTK's mapper, the same bars (vtkPTGridBarsSource on the mesh's bounds) as an actor with
    the colour and the default vtkProperty the mapper's own bar actor has."""
    bars = pt.vtkPTGridBarsSource()
    bars.SetBounds(scene.mesh.GetBounds())
    bars.SetNumberOfPlanes(planes)
    bars.SetWidth(width)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(bars.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*color)
    scene.actors.append(actor)
    scene.grid_bars = (planes, width, color)
    scene.notes.append("grid bars: %d planes per axis, width %g of the diagonal (%d bars)"
                       % (planes, width, bars.GetNumberOfBars()))


def scene_grid_bars(args):
    # The paper's grid bars (section 4) in the built-in scene: the bars on
    # the box's faces and two planes per axis, half inside the mesh, cut
    # the segments of every pixel they cover.
    scene = builtin_scene("grid_bars")
    add_grid_bars(scene, 2, width=0.01)
    scene.reset_clipping_range()
    return scene


def read_mesh(args, filename, array):
    path = os.path.join(args.data_dir, filename)
    if not os.path.isfile(path):
        print("SKIP: %s is absent (set PT_DATA_DIR or provide ../shared/data)" % path)
        sys.exit(SKIP)
    data = pt.scene.read_dataset(path)
    check(data is not None and data.GetNumberOfCells() > 0, "%s: no cells read" % path)
    check(data.GetPointData().GetArray(array) is not None, "%s: no point array %r" % (path, array))
    mesh = pt.scene.tetrahedra(data)
    mesh.GetPointData().SetActiveScalars(array)
    return mesh


def data_scene(args, name, filename, array, colors, opacities, azimuth, elevation,
               size=(320, 240), zoom=1.0):
    """colors, opacities: control points at fractions of the array's range."""
    mesh = read_mesh(args, filename, array)
    lo, hi = mesh.GetPointData().GetArray(array).GetRange()
    b = mesh.GetBounds()
    diagonal = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
    at = lambda t: lo + t * (hi - lo)  # noqa: E731
    prop = make_property([(at(t), r, g, bb) for t, r, g, bb in colors],
                         [(at(t), a) for t, a in opacities], diagonal / 30.0)
    scene = Scene(name, mesh, array, prop, [0.0, 0.0, 0.0], size, convex=False)
    scene.reset_camera(azimuth, elevation, zoom)
    scene.notes.append("%s '%s' in [%g, %g], %d tetrahedra, unit distance %g (diagonal / 30)"
                       % (filename, array, lo, hi, mesh.GetNumberOfCells(), diagonal / 30.0))
    return scene


# Colour ramps on [0, 1] (fractions of the data range).
RAMP = [(0.0, 0.05, 0.1, 0.45), (0.25, 0.1, 0.55, 1.0), (0.5, 0.95, 0.9, 0.3),
        (0.75, 1.0, 0.35, 0.1), (1.0, 1.0, 1.0, 1.0)]


def scene_bluntfin(args):
    # Density 0.19 .. 4.98, median 0.89: the compressed flow in front of the
    # fin and its shock show; the free stream stays faint.
    return data_scene(args, "bluntfin", "bluntfin_tets_merged.vtu", "Density", RAMP,
                      [(0.0, 0.0), (0.12, 0.0), (0.18, 0.05), (0.3, 0.3), (0.5, 0.5), (1.0, 0.9)],
                      azimuth=35, elevation=25, zoom=1.8)


def scene_comb(args):
    # Density 0.198 .. 0.710, median 0.28: the dense core of the combustor.
    return data_scene(args, "comb", "comb_tets_merged.vtu", "Density", RAMP,
                      [(0.0, 0.0), (0.15, 0.0), (0.3, 0.04), (0.55, 0.3), (0.8, 0.5), (1.0, 0.9)],
                      azimuth=40, elevation=20, zoom=1.6)


def scene_spx(args):
    # scalars 0 .. 2.25, median 0.16 (SPX, non-convex).
    return data_scene(args, "spx", "spx.vtk", "scalars", RAMP,
                      [(0.0, 0.0), (0.02, 0.0), (0.1, 0.05), (0.4, 0.3), (0.7, 0.6), (1.0, 0.9)],
                      azimuth=30, elevation=20, size=(256, 256), zoom=1.5)


def scene_fertility_grid_bars(args):
    # A real non-convex mesh in the bars' lattice: the interior bars pass
    # through the sculpture's volume.
    scene = scene_fertility(args)
    scene.name = "fertility_grid_bars"
    add_grid_bars(scene, 2)
    scene.reset_clipping_range()
    return scene


def scene_fertility(args):
    # heat 0 .. 1 on the genus-4 sculpture: the heat bands.
    return data_scene(args, "fertility", "fertility_ftetwild.vtu", "heat", RAMP,
                      [(0.0, 0.02), (0.3, 0.05), (0.35, 0.6), (0.4, 0.05), (0.65, 0.05),
                       (0.7, 0.6), (0.75, 0.05), (1.0, 0.3)],
                      azimuth=20, elevation=15, zoom=1.6)


SCENES = {
    "builtin": scene_builtin,
    "builtin_dense": scene_builtin_dense,
    "builtin_diverging": scene_builtin_diverging,
    "builtin_offset": scene_builtin_offset,
    "builtin_huge": scene_builtin_huge,
    "builtin_tiny": scene_builtin_tiny,
    "builtin_opaque_unit": scene_builtin_opaque_unit,
    "builtin_wide_clipping": scene_builtin_wide_clipping,
    "builtin_clipped": scene_builtin_clipped,
    "builtin_opacity_one": scene_builtin_opacity_one,
    "builtin_inside": scene_builtin_inside,
    "builtin_wide": scene_builtin_wide,
    "builtin_far": scene_builtin_far,
    "boundary_layer": scene_boundary_layer,
    "opaque_sphere": scene_opaque_sphere,
    "bluntfin": scene_bluntfin,
    "comb": scene_comb,
    "spx": scene_spx,
    "fertility": scene_fertility,
    "grid_bars": scene_grid_bars,
    "fertility_grid_bars": scene_fertility_grid_bars,
}


# --- rendering ----------------------------------------------------------------

def make_window(scene):
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(scene.background)
    renderer.SetActiveCamera(scene.camera)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*scene.size)
    window.AddRenderer(renderer)
    return renderer, window


def render_volume(scene, mapper, label):
    """Renders the volume (and the actors) with `mapper`; returns (RGB uint8, seconds, volume):
    volume is our mapper's float image of the volume alone (premultiplied RGBA (H, W, 4), row 0
    at the top; None for other mappers)."""
    renderer, window = make_window(scene)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(scene.prop)
    renderer.AddVolume(volume)
    ours = isinstance(mapper, pt.vtkPTVolumeMapper)
    if ours and scene.grid_bars:
        # The mapper draws the bars (the scene's actors hold the same ones).
        planes, width, color = scene.grid_bars
        mapper.SetGridBars(planes)
        mapper.SetGridBarsWidth(width)
        mapper.SetGridBarsColor(*color)
    else:
        for actor in scene.actors:
            renderer.AddActor(actor)
    clipping = scene.camera.GetClippingRange()
    if ours:
        mapper.CaptureVolumeImageOn()
    start = time.perf_counter()
    window.Render()
    window.WaitForCompletion()
    seconds = time.perf_counter() - start
    if ours:
        # The A-buffer starts at 8 fragments a pixel and grows from the last
        # frame's count: a first frame that needs more is drawn in cell order
        # (GetLastFrameFellBack). Draw again until it fits (the budget, 512
        # MiB, is far above what these scenes need).
        for _ in range(3):
            if not mapper.GetLastFrameFellBack():
                break
            print("  %s: the A-buffer overflowed (%d fragments), drawing again"
                  % (label, mapper.GetLastABufferFragments()))
            start = time.perf_counter()
            window.Render()
            window.WaitForCompletion()
            seconds = time.perf_counter() - start
        check(not mapper.GetLastFrameFellBack(), "%s: the A-buffer still overflows" % label)
    check(scene.camera.GetClippingRange() == clipping, "%s: the clipping range changed" % label)
    rgb = pt.images.grab_rgb(window)
    volume = None
    if ours:
        image = mapper.GetLastVolumeImage()
        w, h = scene.size
        check(image.GetDimensions()[:2] == (w, h), "%s: no float image of the volume" % label)
        volume = pt.images.to_numpy(image).astype(np.float64)
    window.Finalize()
    return rgb, seconds, volume


def pt_mapper(scene, method, ordering=None):
    """vtkPTVolumeMapper with `method` and `ordering` (default: the mapper's, automatic)."""
    mapper = pt.vtkPTVolumeMapper()
    mapper.SetInputData(scene.mesh)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectScalarArray(scene.array)
    mapper.SetMethod(method)
    if ordering is not None:
        mapper.SetOrdering(ordering)
    mapper.SynchronizeTimingOn()
    return mapper


def vtk_pt_mapper(scene):
    mapper = vtk.vtkOpenGLProjectedTetrahedraMapper()
    mapper.SetInputData(scene.mesh)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectScalarArray(scene.array)
    return mapper


def opaque_layer(scene):
    """Colour and depth of the actors drawn alone (no volume), as VTK's depth buffer has them."""
    renderer, window = make_window(scene)
    for actor in scene.actors:
        renderer.AddActor(actor)
    window.Render()
    window.WaitForCompletion()
    color = pt.images.window_image(window)
    depth = pt.images.window_image(window, depth=True)
    color_pixels, depth_pixels = pt.images.to_numpy(color), pt.images.to_numpy(depth)
    window.Finalize()
    return color, depth, color_pixels, depth_pixels


def render_reference(scene, linear_tau, layer=None):
    """(RGBA float (H, W, 4) row 0 at the top, seconds of Render)."""
    ref = pt.vtkPTReferenceRenderer()
    ref.SetInputData(scene.mesh)
    ref.SetScalarArrayName(scene.array)
    ref.SetVolumeProperty(scene.prop)
    if linear_tau:
        ref.SetOpacityModelToLinearTau()
    ref.SetCamera(scene.camera)
    ref.SetSize(*scene.size)
    ref.SetBackground(scene.background)
    if layer is not None:
        ref.SetOpaqueLayerImages(layer[0], layer[1])
    check(ref.Render() == 1, "the reference renderer failed")
    rgba = pt.images.reference_rgba(ref).astype(np.float64)
    return rgba, ref.GetLastRenderTime(), ref


def metrics(image, reference):
    """RMSE, PSNR (peak 1), largest error, count of pixels off by >= 2/255 (1.5/255: 8-bit
    errors are whole steps), the worst pixel; on RGB, both 8-bit or both float in [0, 1]."""
    d = pt.compare.Difference(image, reference)
    return {"rmse": d.rmse, "psnr": d.psnr, "max": d.max,
            "bad_pixels": d.pixels_at_least(1.5 / 255.0), "worst": list(d.worst_pixel())}


def describe(name, m, seconds):
    line = ("  %-26s PSNR %7.2f dB  RMSE %.6f  max %.4f (%5.1f/255)  pixels >= 2/255: %6d  "
            "worst at row %d col %d  [%.3f s]"
            % (name, m["psnr"], m["rmse"], m["max"], 255 * m["max"], m["bad_pixels"],
               m["worst"][0], m["worst"][1], seconds))
    f = m.get("float")
    if f is not None:
        line += ("  float: PSNR %7.2f dB  RMSE %.3e  max %.3e (%.4f/255) at row %d col %d"
                 % (f["psnr"], f["rmse"], f["max"], 255 * f["max"], f["worst"][0], f["worst"][1]))
    return line


# --- main ---------------------------------------------------------------------

def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output-dir", required=True)
    parser.add_argument("--data-dir", default=os.environ.get("PT_DATA_DIR", ""))
    parser.add_argument("--size", type=int, nargs=2, metavar=("W", "H"))
    parser.add_argument("scene", choices=sorted(SCENES))
    args = parser.parse_args()
    import_vtk()
    out_dir = os.path.join(args.output_dir, args.scene)
    os.makedirs(out_dir, exist_ok=True)

    scene = SCENES[args.scene](args)
    if args.size:
        scene.size = tuple(args.size)
    cam = scene.camera
    print("scene %s: %d x %d, %d tetrahedra, %s projection, view angle %g, clipping range %s, "
          "background %s, %s"
          % (scene.name, scene.size[0], scene.size[1], scene.mesh.GetNumberOfCells(),
             "parallel" if cam.GetParallelProjection() else "perspective", cam.GetViewAngle(),
             list(cam.GetClippingRange()), scene.background,
             "convex" if scene.convex else "non-convex"))
    for note in scene.notes:
        print("  " + note)

    def save(tag, rgb):
        pt.images.write_png(os.path.join(out_dir, "%s_%s.png" % (scene.name, tag)), rgb)

    # The references.
    layer = None
    if scene.actors:
        color, depth, color_pixels, depth_pixels = opaque_layer(scene)
        layer = (color, depth)
        covered = float(np.mean(depth_pixels < 1.0))
        print("  opaque layer: %.1f%% of the pixels, depth in [%.4f, %.4f]"
              % (100 * covered, float(depth_pixels.min()), float(depth_pixels.max())))
        check(covered > 0.01, "the opaque actors cover no pixel")
        save("opaque_layer", color_pixels)
    ref_rgba, ref_seconds, ref = render_reference(scene, linear_tau=False, layer=layer)
    ref8 = pt.compare.to_8bit(ref_rgba[..., :3])
    print("  reference (vtk model):        %.3f s, %d threads, %d segments, %d pieces"
          % (ref_seconds, ref.GetNumberOfThreadsUsed(), ref.GetNumberOfSegments(),
             ref.GetNumberOfPieces()))
    lt_rgba, lt_seconds, _ = render_reference(scene, linear_tau=True, layer=layer)
    lt8 = pt.compare.to_8bit(lt_rgba[..., :3])
    print("  reference (linear-tau model): %.3f s" % lt_seconds)
    save("reference", ref8)
    save("reference_linear_tau", lt8)

    # Is the comparison meaningful: the volume covers part of the image and
    # is neither invisible nor saturated.
    bg8 = pt.compare.to_8bit(np.asarray(scene.background, dtype=np.float64))
    if layer is not None:
        base = pt.compare.to_8bit(color_pixels / 255.0)
        # What the volume is composited over: the opaque layer's colour, as
        # the reference has it (and the window holds it).
        under = color_pixels / 255.0
    else:
        base = np.broadcast_to(bg8, ref8.shape)
        under = np.broadcast_to(np.asarray(scene.background, dtype=np.float64), ref8.shape)
    differs = np.abs(ref8.astype(np.int32) - base.astype(np.int32)).max(axis=2) > 4
    alpha = ref_rgba[..., 3]
    saturated = float(np.mean(ref8.min(axis=2) >= 250))
    print("  reference: %.1f%% of the pixels show the volume, alpha mean %.3f max %.3f, "
          "%.1f%% saturated white, mean RGB %.3f"
          % (100 * float(np.mean(differs)), float(alpha.mean()), float(alpha.max()),
             100 * saturated, float(ref8.mean()) / 255))
    check(np.mean(differs) >= 0.02, "the volume shows in under 2% of the reference image")
    check(saturated < 0.5, "the reference image is mostly saturated")

    # The methods.
    results = {}
    # Asserted: the exact method with the mapper's default ordering,
    # automatic: MPVO (an exact visibility order) for convex meshes; for
    # non-convex ones MPVO checked per pixel, the A-buffer where the check
    # fails. The orderings one by one are printed too (the centroid order is
    # approximate: it fails on the boundary layer's thin cells).
    exact_main = "exact"
    M = pt.vtkPTVolumeMapper
    runs = [
        ("exact", lambda: pt_mapper(scene, M.EXACT), False),
        ("exact_centroid", lambda: pt_mapper(scene, M.EXACT, M.ORDERING_CENTROID), False),
        ("exact_mpvo", lambda: pt_mapper(scene, M.EXACT, M.ORDERING_MPVO), False),
        ("exact_oi", lambda: pt_mapper(scene, M.EXACT, M.ORDERING_ORDER_INDEPENDENT), False),
        ("classic", lambda: pt_mapper(scene, M.CLASSIC), False),
        ("vtk_pt", lambda: vtk_pt_mapper(scene), True),
    ]
    print("  against the reference (vtk_pt against the linear-tau reference):")
    for name, make, linear_tau in runs:
        mapper = make()
        rgb, seconds, volume = render_volume(scene, mapper, name)
        extra = ""
        if isinstance(mapper, pt.vtkPTVolumeMapper):
            seconds = mapper.GetLastRenderTime()
            used = mapper.GetLastOrderingUsed()
            extra = " (%s" % M.GetOrderingName(used)
            if used == M.ORDERING_ORDER_INDEPENDENT:
                extra += ", A-buffer %d fragments" % mapper.GetLastABufferFragments()
            if mapper.GetLastNumberOfCellsInCycles() > 0:
                extra += ", %d cells in cycles" % mapper.GetLastNumberOfCellsInCycles()
            extra += ")"
            m_ordering = M.GetOrderingName(used)
        m = metrics(rgb, lt8 if linear_tau else ref8)
        if volume is not None:
            # In float: RGB = C + (1 - A) * what lies behind, against the reference unrounded.
            composited = pt.compare.composite(volume, under)
            m["float"] = metrics(composited, ref_rgba[..., :3])
        m["seconds"] = seconds
        if isinstance(mapper, pt.vtkPTVolumeMapper):
            m["ordering"] = m_ordering
        results[name] = m
        print(describe(name, m, seconds) + extra)
        save(name, rgb)
        save(name + "_error_x10", pt.compare.error_image(rgb, lt8 if linear_tau else ref8))
        check(all(math.isfinite(m[k]) or (k == "psnr" and m[k] == float("inf"))
                  for k in ("rmse", "psnr", "max")), "%s: metrics not finite" % name)

    summary = {"scene": scene.name, "size": list(scene.size),
               "tetrahedra": scene.mesh.GetNumberOfCells(), "asserted": exact_main,
               "reference_s": ref_seconds,
               "methods": {k: dict({"psnr": round(v["psnr"], 2),
                                    "max_255": round(255 * v["max"], 2), "rmse": v["rmse"],
                                    "bad_pixels": v["bad_pixels"],
                                    "seconds": round(v["seconds"], 4)},
                                   **({"ordering": v["ordering"]} if "ordering" in v else {}),
                                   **({"float": {"psnr": round(v["float"]["psnr"], 2),
                                                 "rmse": v["float"]["rmse"],
                                                 "max": v["float"]["max"],
                                                 "max_255": round(255 * v["float"]["max"], 4)}}
                                      if "float" in v else {}))
                           for k, v in results.items()}}
    print("ACCURACY " + json.dumps(summary))

    m = results[exact_main]
    expected = "mpvo" if scene.convex else "order-independent"
    if m.get("ordering") != expected:
        print("note: automatic ordering used %s on this %s mesh (expected %s)"
              % (m.get("ordering"), "convex" if scene.convex else "non-convex", expected))
    print("asserted: %s, ordering %s (PSNR >= %g dB, largest error < %g/255; in float, "
          "largest error < %g/255)" % (exact_main, m.get("ordering"), EXACT_MIN_PSNR,
                                       255 * EXACT_MAX_ERROR, 255 * EXACT_FLOAT_MAX_ERROR))
    check(m["psnr"] >= EXACT_MIN_PSNR,
          "%s: PSNR %.2f dB < %g dB" % (exact_main, m["psnr"], EXACT_MIN_PSNR))
    check(m["max"] < EXACT_MAX_ERROR,
          "%s: largest error %.4f (%g/255) >= %g/255"
          % (exact_main, m["max"], 255 * m["max"], 255 * EXACT_MAX_ERROR))
    check(m["float"]["max"] < EXACT_FLOAT_MAX_ERROR,
          "%s: largest float error %.3e (%.4f/255) >= %g/255"
          % (exact_main, m["float"]["max"], 255 * m["float"]["max"], 255 * EXACT_FLOAT_MAX_ERROR))
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
