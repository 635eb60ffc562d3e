#!/usr/bin/env python3
"""Embedded isosurfaces against the exact CPU reference, one scene and case per test.

usage: TestIsosurfaces.py --output-dir DIR [--data-dir DIR] SCENE CASE

An isosurface of value v, colour c and opacity a is composited where a
pixel's ray crosses v, C += T a c, T *= 1 - a, between the volume in front
and the volume behind (ptIsosurfaces.h, README "Isosurfaces"). The values
are the volume property's isovalues, the opacities and colours the
mapper's and the reference's (set from tf.json's "isosurfaces" key by
projectedtetra.scene.apply_isosurfaces). SCENE is one of TestShading.py's
scenes (TestAccuracy's and builtin_degenerate) or layers (faces, below). CASE, values as fractions
of the scalar range:
  - one: one transparent surface at 0.5, the transfer function's colour;
  - nested: three at 0.3, 0.5, 0.7, transparent, their own colours;
  - opaque: one at 0.5 of opacity 1 (what lies behind it is hidden);
  - default: one at 0.45 with the default colour and opacity (the
    transfer function's at the value, as VTK's isosurface blend);
  - shaded: nested, lit by a headlight (the cell's gradient their normal);
  - out_of_range: values below, above and at +-infinity: nothing drawn,
    no error (the image is the plain one);
  - nan: a NaN value and the one of "one": one clear error (said once
    over two frames) and the other surface drawn;
  - faces: on the scene "layers" (integer scalars, the z index of a
    tetrahedralized grid), values 2, 4 and 7 on the mesh's faces and 5.5
    between them.
On builtin_degenerate the reference renders the mesh without its 60
degenerate cells (without_degenerate says why); the methods render all of it.
Both methods render with CaptureVolumeImage; every pixel of the float
image must be finite; EXACT's must be within 1/255 of the reference's
everywhere (and its alpha), asserted; CLASSIC (marching tetrahedra) is
printed. The surfaces must change the reference by more than 4/255
somewhere (except out_of_range, where they must change nothing). Images
and |error| x 10 go to DIR/isosurfaces/SCENE_CASE/; one line
"ISOSURFACES {json}" summarizes the numbers.

Run with the system Python and PYTHONPATH = the build's site-packages, under
a display (Xvfb). Exit status: 0 pass, 1 fail, 125 skip (data absent).
"""
import argparse
import json
import math
import os
import sys

import numpy as np
from vtkmodules.util.vtkConstants import VTK_STRING

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import TestAccuracy as ta  # noqa: E402 (the scenes, the rendering helpers)
import TestShading as ts  # noqa: E402 (its extra scenes, the lights)

# Not to be loosened: the split at the crossings is exact.
MAX_FLOAT_ERROR = 1.0 / 255.0
CASES = ("one", "nested", "opaque", "default", "shaded", "out_of_range", "nan", "faces")


def scene_layers(args):
    """An 8 x 8 x 8 image of integer scalars, the z index (0 .. 8), tetrahedralized: the
    isosurfaces of integer values lie on the mesh's faces, where two cells compute the
    scalar each in its own rounding (the crossing must be counted once, not twice or never)."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk
    image = vtkImageData()
    image.SetDimensions(9, 9, 9)
    image.SetSpacing(0.125, 0.125, 0.125)
    k = np.repeat(np.arange(9, dtype=np.float64), 81)
    array = numpy_to_vtk(k, deep=True)
    array.SetName("layer")
    image.GetPointData().AddArray(array)
    mesh = ta.pt.scene.tetrahedra(image)
    mesh.GetPointData().SetActiveScalars("layer")
    prop = ta.make_property([(0.0, 0.1, 0.2, 0.6), (8.0, 1.0, 0.8, 0.3)],
                            [(0.0, 0.05), (8.0, 0.3)], 0.5)
    scene = ta.Scene("layers", mesh, "layer", prop, [0.0, 0.0, 0.0], (256, 256), convex=True)
    scene.reset_camera(30, 25, 1.3)
    scene.notes.append("integer scalars on an 8^3 grid: integer isosurfaces on the mesh's faces")
    return scene


def isosurfaces(case, lo, hi):
    """tf.json's "isosurfaces" list for `case` over the scalar range [lo, hi]."""
    at = lambda t: lo + t * (hi - lo)  # noqa: E731
    if case in ("one", "default"):
        return [[at(0.5 if case == "one" else 0.45), 0.5]]
    if case == "faces":
        # On the layers' faces (integer values), and one between them.
        return [[2.0, 0.4, 1.0, 0.3, 0.2], [4.0, 0.4, 0.3, 1.0, 0.3], [5.5, 0.3], [7.0, 0.5]]
    if case in ("nested", "shaded"):
        return [[at(0.3), 0.35, 1.0, 0.25, 0.1], [at(0.5), 0.3, 0.2, 1.0, 0.3],
                [at(0.7), 0.6, 0.3, 0.4, 1.0]]
    if case == "opaque":
        return [[at(0.5), 1.0, 0.9, 0.85, 0.6]]
    if case == "out_of_range":
        return [[lo - 1.0 - abs(lo), 1.0], [hi + 1.0 + abs(hi), 1.0], [-math.inf, 1.0],
                [math.inf, 1.0]]
    if case == "nan":
        return [[math.nan, 0.8], [at(0.5), 0.5]]
    raise ValueError(case)


class Errors:
    """Counts a VTK object's ErrorEvents and keeps their text (instead of printing them)."""

    def __init__(self, obj):
        self.texts = []

        def on_error(caller, event, text):
            self.texts.append(text)

        on_error.CallDataType = VTK_STRING
        obj.AddObserver("ErrorEvent", on_error)


def without_degenerate(scene):
    """builtin_degenerate's mesh without the 60 cells TestShading.scene_builtin_degenerate
    adds (flat, nearly flat: 1e-9 of their size thick, a repeated point). Their volume is
    nothing, but an isosurface crossing one is a visible patch: the double-precision
    reference keeps the nearly flat ones (and some "flat" ones, whose fourth point, the
    triangle's centroid, rounds off its plane), while the exact method's single-precision
    planes cannot hold them and draws none; so the exact image is compared with the
    reference's of the mesh without them."""
    mesh = ta.vtk.vtkUnstructuredGrid()
    mesh.DeepCopy(scene.mesh)
    n = mesh.GetNumberOfCells()
    from vtkmodules.vtkCommonDataModel import vtkCellArray
    from vtkmodules.vtkCommonCore import vtkIdList
    cells = vtkCellArray()
    ids = vtkIdList()
    for c in range(n - 60):
        mesh.GetCellPoints(c, ids)
        cells.InsertNextCell(ids)
    mesh.SetCells(10, cells)  # VTK_TETRA
    scene.notes.append("the reference without the 60 degenerate cells (the exact method draws "
                       "none of them; every pixel is checked finite)")
    return mesh


SCENES = dict(ts.SCENES)
SCENES["layers"] = scene_layers


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output-dir", required=True)
    parser.add_argument("--data-dir", default=os.environ.get("PT_DATA_DIR", ""))
    parser.add_argument("scene", choices=sorted(SCENES))
    parser.add_argument("case", choices=CASES)
    args = parser.parse_args()
    ts.import_vtk()
    pt, M = ta.pt, ta.pt.vtkPTVolumeMapper
    scene = SCENES[args.scene](args)
    lo, hi = scene.mesh.GetPointData().GetArray(scene.array).GetRange()
    tf = {"isosurfaces": isosurfaces(args.case, lo, hi)}
    out_dir = os.path.join(args.output_dir, "isosurfaces", "%s_%s" % (scene.name, args.case))
    os.makedirs(out_dir, exist_ok=True)
    print("scene %s, case %s: %d x %d, %d tetrahedra, scalars in [%g, %g], isosurfaces %s"
          % (scene.name, args.case, scene.size[0], scene.size[1], scene.mesh.GetNumberOfCells(),
             lo, hi, json.dumps(tf["isosurfaces"])))
    for note in scene.notes:
        print("  " + note)
    lights = None
    if args.case == "shaded":
        ts.shading_property(scene)
        lights = ts.make_lights("headlight", scene.camera)
        ts.use_lights(lights)

    def save(tag, rgb):
        pt.images.write_png(os.path.join(out_dir, "%s.png" % tag), rgb)

    reference_mesh = scene.mesh
    if scene.name == "builtin_degenerate":
        reference_mesh = without_degenerate(scene)

    def reference(with_surfaces):
        ref = pt.vtkPTReferenceRenderer()
        ref.SetInputData(reference_mesh)
        ref.SetScalarArrayName(scene.array)
        ref.SetVolumeProperty(scene.prop)
        if lights is not None:
            ref.SetLights(lights)
        pt.scene.apply_isosurfaces(tf if with_surfaces else {}, scene.prop, ref)
        if args.case == "default":
            ref.SetIsosurfaceOpacity(0, -1.0)
        ref.SetCamera(scene.camera)
        ref.SetSize(*scene.size)
        ref.SetBackground(scene.background)
        if layer is not None:
            ref.SetOpaqueLayerImages(layer[0], layer[1])
        errors = Errors(ref)
        ta.check(ref.Render() == 1, "the reference renderer failed")
        return pt.images.reference_rgba(ref).astype(np.float64), ref.GetLastRenderTime(), errors

    layer, under = None, np.asarray(scene.background, dtype=np.float64)
    if scene.actors:
        color, depth, color_pixels, _ = ta.opaque_layer(scene)
        layer = (color, depth)
        under = color_pixels / 255.0
    ref_rgba, ref_seconds, ref_errors = reference(True)
    plain_rgba, _, _ = reference(False)
    ta.check(np.all(np.isfinite(ref_rgba)), "the reference image has non-finite pixels")
    under = np.broadcast_to(under, ref_rgba[..., :3].shape)
    ref8 = pt.compare.to_8bit(ref_rgba[..., :3])
    save("reference", ref8)
    save("reference_plain", pt.compare.to_8bit(plain_rgba[..., :3]))
    change = float(np.abs(ref_rgba - plain_rgba).max())
    print("  reference: %.3f s; the isosurfaces change it by up to %.1f/255; %d error(s)%s"
          % (ref_seconds, 255 * change, len(ref_errors.texts),
             (": " + ref_errors.texts[0]) if ref_errors.texts else ""))
    summary = {"scene": scene.name, "case": args.case, "size": list(scene.size),
               "tetrahedra": scene.mesh.GetNumberOfCells(), "reference_s": ref_seconds,
               "isosurface_change_255": round(255 * change, 2)}
    failures = []
    if args.case == "out_of_range":
        if change != 0.0:
            failures.append("values outside the range change the reference by %.3g" % change)
    elif not change > 4.0 / 255.0:
        failures.append("the isosurfaces change the reference by %.2f/255 only" % (255 * change))
    want_errors = 1 if args.case == "nan" else 0
    if len(ref_errors.texts) != want_errors:
        failures.append("reference: %d errors, expected %d" % (len(ref_errors.texts), want_errors))
    if args.case == "nan" and not (ref_errors.texts and "NaN" in ref_errors.texts[0]):
        failures.append("reference: the error does not say NaN")

    for method in (M.EXACT, M.CLASSIC):
        name = M.GetMethodName(method)
        mapper = ta.pt_mapper(scene, method)
        pt.scene.apply_isosurfaces(tf, scene.prop, mapper)
        if args.case == "default":
            mapper.SetIsosurfaceOpacity(0, -1.0)
        errors = Errors(mapper)
        rgb, seconds, volume = ta.render_volume(scene, mapper, name)
        if args.case == "nan":
            # Said once: a second frame of the same state says nothing more.
            ta.render_volume(scene, mapper, name)
        ts.judge(name, method == M.EXACT, mapper, rgb, seconds, volume, under, ref_rgba, ref8,
                 save, summary, failures, MAX_FLOAT_ERROR, note="; %d error(s)" % len(errors.texts))
        if len(errors.texts) != want_errors:
            failures.append("%s: %d errors, expected %d: %s"
                            % (name, len(errors.texts), want_errors, errors.texts))
    print("ISOSURFACES " + json.dumps(summary))
    return ta.finish(failures)


if __name__ == "__main__":
    sys.exit(main())
