#!/usr/bin/env python3
"""Shading (the volume property's Shade) against the exact CPU reference, one scene and lights per test.

usage: TestShading.py --output-dir DIR [--data-dir DIR] [--gradient cell|smoothed] SCENE LIGHTS

The emission is lit from each cell's constant scalar gradient with the
renderer's lights and the property's Ambient, Diffuse, Specular and
SpecularPower, in the model of VTK 9.2's GPU ray cast mapper (ptShading.h).
SCENE is one of TestAccuracy.py's scenes (the same meshes, transfer
functions and cameras), or:
  - builtin_parallel: the built-in scene under parallel projection;
  - builtin_degenerate: the built-in scene with 60 more cells that are flat
    (four coplanar points: no volume, the gradient undefined), nearly flat
    (1e-9 of the mesh's size thick, the gradient huge) or with a repeated
    point, their scalars spanning the whole range.
LIGHTS is
  - headlight: one headlight of intensity 1 (VTK's default lighting: light
    and view along each pixel's ray);
  - one: one directional scene light from above and to the side;
  - two: that scene light and a camera light, coloured, one with an ambient
    colour (VTK's general path: ambient not times the colour);
  - lightkit: ParaView's default light kit (vtkLightKit: key, fill, back and
    head lights, camera lights of intensities below 1).
--gradient smoothed lights with the smoothed per-point gradient
(SetShadeGradient(SMOOTHED_GRADIENT), ptPointGradients.h: per point the
volume-weighted mean of its cells' gradients, interpolated at each
segment's midpoint), in both methods and the reference; the exact method is
then asserted within 1/255 of the reference the same way, and the smoothed
reference must differ from the cell-gradient one by more than 1/255
somewhere (the option has an effect); classic (each corner vertex lit with
its point's gradient, the thick vertex at the midpoint of its ends) is
printed.
The property: Shade on, Ambient 0.2, Diffuse 0.7, Specular 0.5,
SpecularPower 20 (the specular highlights strong, so that an error in them
shows). Both methods render with CaptureVolumeImage; the float image of the
volume composited in float over the background must have every pixel
finite; EXACT's must be within 1/255 of the reference's float image
everywhere (and its alpha within 1/255), asserted, as the exact method is
exact with shading too; CLASSIC (lit once per cell, from the ray to its
centroid) is printed. A check that shading is on at all: the exact image
must differ from the unshaded reference by more than 4/255 somewhere. The
images and |error| x 10 go to DIR/shading/SCENE_LIGHTS/; one line
"SHADING {json}" summarizes the numbers.

Run with the system Python and PYTHONPATH = the build's site-packages, under
a display (Xvfb). Exit status: 0 pass, 1 fail, 125 skip (data absent).
"""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import TestAccuracy as ta  # noqa: E402 (the scenes, the rendering helpers)

# Not to be loosened: the lit emission is exact, as the unlit one is.
MAX_FLOAT_ERROR = 1.0 / 255.0
LIGHTS = ("headlight", "one", "two", "lightkit")


def scene_builtin_parallel(args):
    scene = ta.builtin_scene("builtin_parallel")
    cam = scene.camera
    distance = cam.GetDistance()
    cam.ParallelProjectionOn()
    cam.SetParallelScale(distance * math.tan(math.radians(cam.GetViewAngle() / 2.0)))
    scene.reset_clipping_range()
    scene.notes.append("parallel projection, scale %g" % cam.GetParallelScale())
    return scene


def scene_builtin_degenerate(args):
    scene = ta.builtin_scene("builtin_degenerate")
    mesh = ta.vtk.vtkUnstructuredGrid()
    mesh.DeepCopy(scene.mesh)
    points = mesh.GetPoints()
    density = mesh.GetPointData().GetArray("density")
    lo, hi = density.GetRange()
    b = mesh.GetBounds()
    size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    centre = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    rng = np.random.default_rng(7)
    kinds = {"flat": 0, "nearly flat": 0, "repeated point": 0}
    for i in range(60):
        kind = ("flat", "nearly flat", "repeated point")[i % 3]
        kinds[kind] += 1
        # A triangle of a tenth of the mesh's size near the centre, its
        # fourth point on it (flat), 1e-9 size off it, or a repeated one.
        o = np.array(centre) + rng.uniform(-0.25, 0.25, 3) * size
        u, v = rng.normal(size=3), rng.normal(size=3)
        pts = [o, o + 0.1 * size * u / np.linalg.norm(u), o + 0.1 * size * v / np.linalg.norm(v)]
        if kind == "flat":
            pts.append((pts[0] + pts[1] + pts[2]) / 3.0)
        elif kind == "nearly flat":
            n = np.cross(pts[1] - pts[0], pts[2] - pts[0])
            pts.append((pts[0] + pts[1] + pts[2]) / 3.0 + 1e-9 * size * n / np.linalg.norm(n))
        else:
            pts.append(pts[1].copy())
        ids = []
        for p, s in zip(pts, (lo, hi, 0.5 * (lo + hi), hi)):
            ids.append(points.InsertNextPoint(*p))
            density.InsertNextValue(s)
        mesh.InsertNextCell(10, 4, ids)  # VTK_TETRA
    scene.mesh = mesh
    scene.notes.append("added cells: %s" % ", ".join("%d %s" % (n, k) for k, n in kinds.items()))
    return scene


SCENES = dict(ta.SCENES)
SCENES["builtin_parallel"] = scene_builtin_parallel
SCENES["builtin_degenerate"] = scene_builtin_degenerate


def import_vtk():
    """TestAccuracy's VTK, and the light classes make_lights needs."""
    ta.import_vtk()
    from vtkmodules.vtkRenderingCore import vtkLight, vtkLightCollection, vtkLightKit
    ta.vtk.vtkLight, ta.vtk.vtkLightCollection, ta.vtk.vtkLightKit = (vtkLight, vtkLightCollection,
                                                                      vtkLightKit)


def use_lights(lights):
    """From now on every window TestAccuracy makes (make_window) has `lights` in its renderer."""
    plain_window = ta.make_window

    def lit_window(s):
        renderer, window = plain_window(s)
        lights.InitTraversal()
        for _ in range(lights.GetNumberOfItems()):
            renderer.AddLight(lights.GetNextItem())
        return renderer, window

    ta.make_window = lit_window


def make_lights(kind, camera):
    """A vtkLightCollection for `kind` (see the module's text); the renderer takes the same lights."""
    lights = ta.vtk.vtkLightCollection()
    if kind == "headlight":
        light = ta.vtk.vtkLight()
        light.SetLightTypeToHeadlight()
        lights.AddItem(light)
        return lights
    fp = camera.GetFocalPoint()
    d = camera.GetDistance()
    if kind in ("one", "two"):
        scene_light = ta.vtk.vtkLight()
        scene_light.SetLightTypeToSceneLight()
        scene_light.SetPosition(fp[0] + 0.6 * d, fp[1] + 0.8 * d, fp[2] + 0.5 * d)
        scene_light.SetFocalPoint(*fp)
        lights.AddItem(scene_light)
    if kind == "two":
        scene_light.SetDiffuseColor(1.0, 0.9, 0.8)
        scene_light.SetAmbientColor(0.3, 0.3, 0.4)
        camera_light = ta.vtk.vtkLight()
        camera_light.SetLightTypeToCameraLight()
        camera_light.SetPosition(-1.0, 0.3, 1.0)  # camera coordinates: from the left
        camera_light.SetFocalPoint(0.0, 0.0, 0.0)
        camera_light.SetColor(0.6, 0.8, 1.0)
        camera_light.SetIntensity(0.7)
        lights.AddItem(camera_light)
    if kind == "lightkit":
        renderer = ta.vtk.vtkRenderer()
        kit = ta.vtk.vtkLightKit()
        kit.AddLightsToRenderer(renderer)
        collection = renderer.GetLights()
        collection.InitTraversal()
        for _ in range(collection.GetNumberOfItems()):
            lights.AddItem(collection.GetNextItem())
    return lights


def shading_property(scene):
    prop = scene.prop
    prop.ShadeOn()
    prop.SetAmbient(0.2)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.5)
    prop.SetSpecularPower(20.0)


def reference(scene, lights, layer, shade=True, gradient=0):
    ref = ta.pt.vtkPTReferenceRenderer()
    ref.SetShadeGradient(gradient)
    ref.SetInputData(scene.mesh)
    ref.SetScalarArrayName(scene.array)
    scene.prop.SetShade(1 if shade else 0)
    ref.SetVolumeProperty(scene.prop)
    ref.SetLights(lights)
    ref.SetCamera(scene.camera)
    ref.SetSize(*scene.size)
    ref.SetBackground(scene.background)
    if layer is not None:
        ref.SetOpaqueLayerImages(layer[0], layer[1])
    ta.check(ref.Render() == 1, "the reference renderer failed")
    scene.prop.ShadeOn()
    return ta.pt.images.reference_rgba(ref).astype(np.float64), ref.GetLastRenderTime()


def judge(name, exact, mapper, rgb, seconds, volume, under, ref_rgba, ref8, save, summary,
          failures, limit, note=""):
    """One method's frame against the reference image: printed (with note), saved with its
    error image, into summary; into failures when a float pixel is not finite or, for the
    exact method, the colour or alpha is `limit` or more off."""
    pt = ta.pt
    finite = bool(np.all(np.isfinite(volume)))
    composited = pt.compare.composite(np.nan_to_num(volume), under)
    m = ta.metrics(composited, ref_rgba[..., :3])
    alpha = float(np.abs(np.nan_to_num(volume[..., 3]) - ref_rgba[..., 3]).max())
    m8 = ta.metrics(rgb, ref8)
    print("  %-8s float: max %.3e (%.4f/255) at row %d col %d, RMSE %.3e, PSNR %.1f dB; "
          "alpha max %.3e; 8-bit window PSNR %.1f dB, max %.0f/255; render %.3f s; %s%s"
          % (name, m["max"], 255 * m["max"], m["worst"][0], m["worst"][1], m["rmse"],
             m["psnr"], alpha, m8["psnr"], 255 * m8["max"], seconds,
             "every pixel finite" if finite else "NON-FINITE PIXELS", note))
    save(name, pt.compare.to_8bit(composited))
    save(name + "_error_x10", pt.compare.error_image(pt.compare.to_8bit(composited), ref8))
    summary[name] = {"max_255": round(255 * m["max"], 4), "rmse": m["rmse"],
                     "psnr": round(m["psnr"], 2), "psnr_8bit": round(m8["psnr"], 2),
                     "max_8bit_255": round(255 * m8["max"]),
                     "alpha_max_255": round(255 * alpha, 4), "finite": finite,
                     "render_s": round(mapper.GetLastRenderTime(), 4)}
    if not finite:
        failures.append("%s: the float image has non-finite pixels" % name)
    if exact and not (m["max"] < limit and alpha < limit):
        failures.append("%s: largest float error %.4f/255, alpha %.4f/255 (limit %g/255)"
                        % (name, 255 * m["max"], 255 * alpha, 255 * limit))
    ta.check(all(math.isfinite(m[k]) for k in ("rmse", "max")), "%s: metrics" % name)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output-dir", required=True)
    parser.add_argument("--data-dir", default=os.environ.get("PT_DATA_DIR", ""))
    parser.add_argument("--gradient", choices=("cell", "smoothed"), default="cell")
    parser.add_argument("scene", choices=sorted(SCENES))
    parser.add_argument("lights", choices=LIGHTS)
    args = parser.parse_args()
    import_vtk()
    pt, M = ta.pt, ta.pt.vtkPTVolumeMapper
    gradient = M.SMOOTHED_GRADIENT if args.gradient == "smoothed" else M.CELL_GRADIENT
    scene = SCENES[args.scene](args)
    shading_property(scene)
    lights = make_lights(args.lights, scene.camera)
    out_dir = os.path.join(args.output_dir, "shading", "%s_%s%s" % (
        args.scene, args.lights, "_smoothed" if gradient == M.SMOOTHED_GRADIENT else ""))
    os.makedirs(out_dir, exist_ok=True)
    print("scene %s, lights %s (%d), %s gradient: %d x %d, %d tetrahedra"
          % (scene.name, args.lights, lights.GetNumberOfItems(), args.gradient, scene.size[0],
             scene.size[1],
             scene.mesh.GetNumberOfCells()))
    for note in scene.notes:
        print("  " + note)

    # The windows' renderers get the same lights (TestAccuracy's make_window makes them).
    use_lights(lights)

    def save(tag, rgb):
        pt.images.write_png(os.path.join(out_dir, "%s.png" % tag), rgb)

    layer, under = None, np.asarray(scene.background, dtype=np.float64)
    if scene.actors:
        color, depth, color_pixels, _ = ta.opaque_layer(scene)
        layer = (color, depth)
        under = color_pixels / 255.0
    ref_rgba, ref_seconds = reference(scene, lights, layer, gradient=gradient)
    ta.check(np.all(np.isfinite(ref_rgba)), "the reference image has non-finite pixels")
    unlit_rgba, _ = reference(scene, lights, layer, shade=False)
    under = np.broadcast_to(under, ref_rgba[..., :3].shape)
    ref8 = pt.compare.to_8bit(ref_rgba[..., :3])
    save("reference", ref8)
    save("reference_unshaded", pt.compare.to_8bit(unlit_rgba[..., :3]))
    lit_change = float(np.abs(ref_rgba[..., :3] - unlit_rgba[..., :3]).max())
    print("  reference: %.3f s; shading changes it by up to %.1f/255"
          % (ref_seconds, 255 * lit_change))

    summary = {"scene": scene.name, "lights": args.lights, "gradient": args.gradient,
               "size": list(scene.size),
               "tetrahedra": scene.mesh.GetNumberOfCells(), "reference_s": ref_seconds,
               "shading_change_255": round(255 * lit_change, 2)}
    failures = []
    if not lit_change > 4.0 / 255.0:
        failures.append("shading changes the reference by %.2f/255 only" % (255 * lit_change))
    if gradient == M.SMOOTHED_GRADIENT:
        cell_rgba, _ = reference(scene, lights, layer)
        smoothing = float(np.abs(ref_rgba[..., :3] - cell_rgba[..., :3]).max())
        save("reference_cell_gradient", pt.compare.to_8bit(cell_rgba[..., :3]))
        print("  the smoothed gradient changes the reference by up to %.1f/255"
              % (255 * smoothing))
        summary["smoothing_change_255"] = round(255 * smoothing, 2)
        if not smoothing > 1.0 / 255.0:
            failures.append("the smoothed gradient changes the reference by %.2f/255 only"
                            % (255 * smoothing))
    for method in (M.EXACT, M.CLASSIC):
        name = M.GetMethodName(method)
        mapper = ta.pt_mapper(scene, method)
        mapper.SetShadeGradient(gradient)
        rgb, seconds, volume = ta.render_volume(scene, mapper, name)
        judge(name, method == M.EXACT, mapper, rgb, seconds, volume, under, ref_rgba, ref8, save,
              summary, failures, MAX_FLOAT_ERROR)
    print("SHADING " + json.dumps(summary))
    return ta.finish(failures)


if __name__ == "__main__":
    sys.exit(main())
