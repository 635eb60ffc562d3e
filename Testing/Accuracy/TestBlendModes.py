#!/usr/bin/env python3
"""The intensity blend modes (maximum, minimum, average) against the exact CPU reference.

usage: TestBlendModes.py --output-dir DIR [--data-dir DIR] SCENE MODE

MODE is maximum, minimum or average (vtkVolumeMapper's blend modes, with
the semantics of VTK's GPU ray cast mapper: see vtkPTVolumeMapper's
SetBlendMode). SCENE is one of TestAccuracy.py's scenes (the same meshes,
transfer functions and cameras), or:
  - builtin_nan: the built-in scene with NaN at the highest densities, where
    the maximum would be; cells with a NaN are skipped by the mapper and by
    the reference, and every pixel of the mapper's float image must be
    finite;
  - builtin_inverted: the built-in scene with its opacity mirrored over the
    scalar range (low densities seen, for the minimum);
  - builtin_average_range: average with AverageIPScalarRange [0.2, 0.7],
    the parts of the rays outside it not counted.
The mapper renders with both methods (the intensity modes draw the exact
method's primitives whichever Method is set) and CaptureVolumeImage; its
float image of the volume, composited in float over the background (or the
opaque layer's colour, for opaque_sphere), must be within 1/255 of the
reference's float image everywhere, and its alpha within 1/255 of the
reference's. The modes need no visibility order: the mapper must report
ordering "none" and a sort time of 0. The images and |error| x 10 go to
DIR/blend/SCENE_MODE/; one line "BLEND {json}" summarizes the numbers.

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

# Not to be loosened: the modes are exact, as the exact method is.
MAX_FLOAT_ERROR = 1.0 / 255.0
MODES = ("maximum", "minimum", "average")


def scene_builtin_nan(args):
    scene = ta.builtin_scene("builtin_nan")
    density = scene.mesh.GetPointData().GetArray("density")
    values = ta.vtk.vtk_to_numpy(density).astype(np.float64)
    # The points of largest density, where the maximum would be: a NaN there
    # must take its cells out, not the pixel.
    chosen = np.argsort(values)[-40::4]
    values[chosen] = np.nan
    array = ta.vtk.numpy_to_vtk(values, deep=1)
    array.SetName("density")
    mesh = ta.vtk.vtkUnstructuredGrid()
    mesh.ShallowCopy(scene.mesh)
    mesh.GetPointData().RemoveArray("density")
    mesh.GetPointData().SetScalars(array)
    scene.mesh = mesh
    scene.notes.append("NaN at %d points" % len(chosen))
    return scene


def scene_builtin_average_range(args):
    scene = ta.builtin_scene("builtin_average_range")
    scene.average_range = (0.2, 0.7)
    scene.notes.append("AverageIPScalarRange %s" % (scene.average_range,))
    return scene


def scene_builtin_inverted(args):
    # The opacity mirrored over the scalar range, so that low densities are
    # seen: what a minimum intensity projection is for.
    scene = ta.builtin_scene("builtin_inverted")
    lo, hi = scene.mesh.GetPointData().GetArray("density").GetRange()
    f = scene.prop.GetScalarOpacity(0)
    nodes = []
    for i in range(f.GetSize()):
        node = [0.0] * 4
        f.GetNodeValue(i, node)
        nodes.append(node)
    f.RemoveAllPoints()
    for x, a, mid, sharp in nodes:
        f.AddPoint(lo + hi - x, a, mid, sharp)
    scene.notes.append("opacity mirrored over [%g, %g]" % (lo, hi))
    return scene


SCENES = dict(ta.SCENES)
SCENES["builtin_inverted"] = scene_builtin_inverted
SCENES["builtin_nan"] = scene_builtin_nan
SCENES["builtin_average_range"] = scene_builtin_average_range


def reference(scene, mode, layer):
    ref = ta.pt.vtkPTReferenceRenderer()
    ref.SetInputData(scene.mesh)
    ref.SetScalarArrayName(scene.array)
    ref.SetVolumeProperty(scene.prop)
    ref.SetCamera(scene.camera)
    ref.SetSize(*scene.size)
    ref.SetBackground(scene.background)
    ref.SetBlendMode(mode)
    if getattr(scene, "average_range", None):
        ref.SetAverageIPScalarRange(*scene.average_range)
    if layer is not None:
        ref.SetOpaqueLayerImages(layer[0], layer[1])
    ta.check(ref.Render() == 1, "the reference renderer failed")
    return ta.pt.images.reference_rgba(ref).astype(np.float64), ref.GetLastRenderTime()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output-dir", required=True)
    parser.add_argument("--data-dir", default=os.environ.get("PT_DATA_DIR", ""))
    parser.add_argument("scene", choices=sorted(SCENES))
    parser.add_argument("mode", choices=MODES)
    args = parser.parse_args()
    ta.import_vtk()
    pt, M = ta.pt, ta.pt.vtkPTVolumeMapper
    mode = M.GetBlendModeFromName(args.mode)
    ta.check(mode > 0, "no blend mode named %s" % args.mode)
    scene = SCENES[args.scene](args)
    out_dir = os.path.join(args.output_dir, "blend", "%s_%s" % (args.scene, args.mode))
    os.makedirs(out_dir, exist_ok=True)
    print("scene %s, blend %s: %d x %d, %d tetrahedra" % (scene.name, args.mode, scene.size[0],
                                                         scene.size[1],
                                                         scene.mesh.GetNumberOfCells()))
    for note in scene.notes:
        print("  " + note)

    def save(tag, rgb):
        pt.images.write_png(os.path.join(out_dir, "%s.png" % tag), rgb)

    layer, under = None, np.asarray(scene.background, dtype=np.float64)
    if scene.actors:
        color, depth, color_pixels, _ = ta.opaque_layer(scene)
        layer = (color, depth)
        under = color_pixels / 255.0
    ref_rgba, ref_seconds = reference(scene, mode, layer)
    under = np.broadcast_to(under, ref_rgba[..., :3].shape)
    ref8 = pt.compare.to_8bit(ref_rgba[..., :3])
    save("reference", ref8)
    shown = float(np.mean(ref_rgba[..., 3] > 2.0 / 255.0))
    print("  reference: %.3f s, %.1f%% of the pixels show the volume, alpha mean %.3f"
          % (ref_seconds, 100 * shown, float(ref_rgba[..., 3].mean())))
    ta.check(shown >= 0.02, "the volume shows in under 2% of the reference image")

    summary = {"scene": scene.name, "mode": args.mode, "size": list(scene.size),
               "tetrahedra": scene.mesh.GetNumberOfCells(), "reference_s": ref_seconds}
    failures = []
    for method in (M.EXACT, M.CLASSIC):
        name = M.GetMethodName(method)
        mapper = ta.pt_mapper(scene, method)
        mapper.SetBlendMode(mode)
        if getattr(scene, "average_range", None):
            mapper.SetAverageIPScalarRange(*scene.average_range)
        rgb, _, volume = ta.render_volume(scene, mapper, name)
        ta.check(np.all(np.isfinite(volume)), "%s: the float image has non-finite pixels" % name)
        composited = pt.compare.composite(volume, under)
        m = ta.metrics(composited, ref_rgba[..., :3])
        alpha = float(np.abs(volume[..., 3] - ref_rgba[..., 3]).max())
        ordering = M.GetOrderingName(mapper.GetLastOrderingUsed())
        print("  %-8s float: max %.3e (%.4f/255) at row %d col %d, RMSE %.3e; alpha max %.3e; "
              "8-bit window max %.1f/255; ordering %s, sort %.4f s, render %.3f s, %d triangles, "
              "%d skipped as transparent"
              % (name, m["max"], 255 * m["max"], m["worst"][0], m["worst"][1], m["rmse"], alpha,
                 255 * ta.metrics(rgb, ref8)["max"], ordering, mapper.GetLastSortTime(),
                 mapper.GetLastRenderTime(), mapper.GetNumberOfTrianglesDrawn(),
                 mapper.GetNumberOfTransparentCells()))
        save(name, pt.compare.to_8bit(composited))
        save(name + "_error_x10", pt.compare.error_image(pt.compare.to_8bit(composited), ref8))
        summary[name] = {"max_255": round(255 * m["max"], 4), "rmse": m["rmse"],
                         "alpha_max_255": round(255 * alpha, 4), "ordering": ordering,
                         "render_s": round(mapper.GetLastRenderTime(), 4)}
        if not (m["max"] < MAX_FLOAT_ERROR and alpha < MAX_FLOAT_ERROR):
            failures.append("%s: largest float error %.4f/255, alpha %.4f/255 (limit %g/255)"
                            % (name, 255 * m["max"], 255 * alpha, 255 * MAX_FLOAT_ERROR))
        if ordering != "none" or mapper.GetLastSortTime() != 0.0:
            failures.append("%s: ordering %s, sort time %g (no sort expected)"
                            % (name, ordering, mapper.GetLastSortTime()))
        # The NaN cells are skipped: dropped from the mesh where the mapper
        # does so for every mode (GetNumberOfNonFiniteCells), else not drawn
        # (counted as transparent).
        nonfinite = getattr(mapper, "GetNumberOfNonFiniteCells", lambda: 0)()
        if args.scene == "builtin_nan" and mapper.GetNumberOfTransparentCells() + nonfinite == 0:
            failures.append("%s: no cell skipped for its NaN" % name)
        ta.check(all(math.isfinite(m[k]) for k in ("rmse", "max")), "%s: metrics" % name)
    print("BLEND " + json.dumps(summary))
    return ta.finish(failures)


if __name__ == "__main__":
    sys.exit(main())
