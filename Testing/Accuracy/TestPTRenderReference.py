#!/usr/bin/env python3
"""`ptrender --method reference`: the exact CPU image of the same scene, one case per ctest test.

usage: TestPTRenderReference.py --ptrender EXE --output-dir DIR CASE

Each case runs ptrender in its own folder DIR/CASE (created afresh). The
reference's --raw is float32 H x W x 4 with RGB the composited pixel and
A = 1 - T; its PNG is that RGB rounded to 8 bits. The mapper's --raw has the
same convention, in float (its float buffer composited over the background),
its PNG is the 8-bit window. The same scene through the mapper's exact
method must agree with the reference, in 8 bits and (raw_float) in float: the scene files,
the clipping range reset when camera.json has none, the background (and
--background-grid), cell scalars and --component all reach both alike.
Exit status: 0 pass, 1 fail. Run with the system Python (/usr/bin/python3:
numpy and vtkmodules), PYTHONPATH = the build's lib/python3/site-packages
(projectedtetra.compare and .images), under a display (the exact method needs OpenGL; the
reference does not).
"""
import argparse
import json
import os
import sys

import numpy as np
from projectedtetra.compare import Difference, to_8bit

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from ptrendertest import (CUBE_CELL_SCALARS, CUBE_POINTS, TRANSPARENT_TF,  # noqa: E402
                          Context as RunContext, check, load_npy, load_png, run_case)

TINY_VECTORS = """# vtk DataFile Version 3.0
point vectors
ASCII
DATASET UNSTRUCTURED_GRID
""" + CUBE_POINTS + """POINT_DATA 8
VECTORS velocity float
0 0 0  0.5 0 0  0 0.5 0  0.5 0.5 0  0 0 0.5  0.5 0 0.5  0 0.5 0.5  0.6 0.6 0.6
"""

CUBE_TF = {
    "color": [[0.0, 0.1, 0.2, 0.9], [0.5, 1.0, 0.6, 0.1], [1.0, 1.0, 1.0, 0.8]],
    "opacity": [[0.0, 0.05], [0.6, 0.5], [1.0, 0.9]],
    "unit_distance": 0.5,
    "background": [0.0, 0.0, 0.0],
}

# The built-in scene's domain is [-1, 1] x [-1, 1] x [-0.44, 0.44]; no
# clipping_range: both methods reset it to the data's bounds.
CAMERA_NO_CLIPPING = {
    "position": [2.2, -2.6, 1.9],
    "focal_point": [0.1, 0.0, 0.0],
    "view_up": [0.0, 0.0, 1.0],
    "view_angle": 28.0,
}


class Context(RunContext):
    def render(self, method, *args, size=(128, 96)):
        """(process, raw float image, PNG uint8), both row 0 at the top."""
        tag = "%s-%d" % (method, len(os.listdir(self.dir)))
        raw, png = self.path(tag + ".npy"), self.path(tag + ".png")
        proc = self.run("--method", method, "--size", size[0], size[1], "--raw", raw,
                        "--output", png, *args)
        check(proc.returncode == 0, "ptrender --method %s failed (status %d)"
              % (method, proc.returncode))
        check("error" not in proc.stderr, "an error on stderr")
        return proc, load_npy(raw, size), load_png(png)[..., :3]


def compare(name, image8, reference8, min_psnr, max_error):
    d = Difference(image8, reference8)
    print("%s: PSNR %.2f dB, largest error %.4f (%g/255)" % (name, d.psnr, d.max, 255 * d.max))
    check(d.psnr >= min_psnr, "%s: PSNR %.2f dB < %g dB" % (name, d.psnr, min_psnr))
    check(d.max <= max_error + 1e-9, "%s: largest error %g/255 > %g/255"
          % (name, 255 * d.max, 255 * max_error))


def check_reference_outputs(raw, png, background):
    """The PNG is the raw RGB rounded; A = 1 - T in [0, 1] with the background where T = 1."""
    rgb = raw[..., :3].astype(np.float64)
    check(np.array_equal(png, to_8bit(rgb)),
          "the PNG is not the raw RGB rounded to 8 bits")
    alpha = raw[..., 3]
    check(alpha.min() >= 0 and alpha.max() <= 1, "raw alpha outside [0, 1]")
    check(alpha.max() > 0.05, "raw alpha is 0 everywhere: no volume")
    empty = alpha == 0
    check(np.count_nonzero(empty) > 0, "no pixel misses the volume")
    if background is not None:
        check(np.abs(rgb[empty] - np.asarray(background)).max() < 1e-6,
              "pixels with A = 0 are not the background")


# --- cases ---------------------------------------------------------------------

def case_builtin(c):
    """The built-in scene: reference against exact, raw and PNG formats, the timing line."""
    proc, raw, png = c.render("reference")
    check("first frame 128x96, reference:" in proc.stdout and " s wall" in proc.stdout,
          "stdout lacks the reference's timing line")
    check("ray segments" in proc.stdout, "stdout lacks the reference's counts")
    check_reference_outputs(raw, png, (0, 0, 0))
    _, exact_raw, exact_png = c.render("exact")
    # The raw is the float buffer composited in float, the PNG the window:
    # over black, the same float rounded to 8 bits.
    check(np.abs(exact_raw[..., :3] * 255.0 - exact_png).max() <= 0.51,
          "exact's PNG is not its raw rounded to 8 bits")
    compare("exact against reference", exact_png, png, 50.0, 1.0 / 255.0)


def case_scene_files(c):
    """tf.json with a background and camera.json without clipping_range: both reset alike."""
    tf = dict(CUBE_TF, color=[[0.0, 0.1, 0.2, 0.9], [0.3, 1.0, 0.6, 0.1], [1.0, 1.0, 1.0, 0.8]],
              opacity=[[0.0, 0.0], [0.05, 0.0], [0.5, 0.3], [1.0, 0.7]], unit_distance=0.2,
              background=[0.2, 0.2, 0.2])
    tf_path = c.write_json("tf.json", tf)
    cam_path = c.write_json("camera.json", CAMERA_NO_CLIPPING)
    _, raw, png = c.render("reference", "--tf", tf_path, "--camera", cam_path,
                           "--save-camera", "reference-camera.json")
    check_reference_outputs(raw, png, tf["background"])
    _, _, exact_png = c.render("exact", "--tf", tf_path, "--camera", cam_path,
                               "--save-camera", "exact-camera.json")
    with open(c.path("reference-camera.json")) as f:
        ref_cam = json.load(f)
    with open(c.path("exact-camera.json")) as f:
        exact_cam = json.load(f)
    print("clipping range: reference %s, exact %s"
          % (ref_cam["clipping_range"], exact_cam["clipping_range"]))
    check(ref_cam == exact_cam, "the two methods used different cameras")
    # Over a grey background the window composites in 8 bits (two more
    # roundings than the reference's one), so this checks the plumbing, not
    # the method's accuracy (Accuracy_* do): a wrong clipping range or
    # background would cost far more.
    compare("exact against reference", exact_png, png, 45.0, 3.0 / 255.0)


# The exact method's --raw against the reference's, in float. Measured on
# llvmpipe (Mesa 22.3.6), built-in scene at 128 x 96, over its black
# background and over the grid alike: largest |difference| 2.08e-5 in RGB,
# 2.28e-5 in A (float32 on the GPU against the reference's 1e-8). The bound,
# 1e-4, leaves a factor ~4 for other GPUs and is 1/39 of 1/255 = 3.9e-3, the
# step the 8-bit window cannot resolve (classic's --raw is off by 3.6e-2).
RAW_FLOAT_MAX_ERROR = 1e-4


def case_raw_float(c):
    """--raw of the exact method (its float buffer, composited in float) against --raw of the
    reference: the same convention, RGB = C + T * background and A = 1 - T, far below 1/255."""
    for args in ((), ("--background-grid",)):
        _, ref_raw, _ = c.render("reference", *args)
        _, exact_raw, _ = c.render("exact", *args)
        alpha = exact_raw[..., 3]
        check(not np.all(alpha == 1), "exact's raw A is 1 everywhere: the window, not the volume")
        check(alpha.min() == 0 and alpha.max() > 0.05,
              "exact's raw A in [%g, %g]: not the volume's opacity" % (alpha.min(), alpha.max()))
        d = np.abs(exact_raw.astype(np.float64) - ref_raw.astype(np.float64))
        print("%s: largest |exact - reference| RGB %.3e, A %.3e (1/255 = %.3e)"
              % (" ".join(args) or "built-in background", d[..., :3].max(), d[..., 3].max(),
                 1 / 255))
        check(d[..., :3].max() < RAW_FLOAT_MAX_ERROR,
              "RGB differs by %.3e >= %.1e" % (d[..., :3].max(), RAW_FLOAT_MAX_ERROR))
        check(d[..., 3].max() < RAW_FLOAT_MAX_ERROR,
              "A differs by %.3e >= %.1e" % (d[..., 3].max(), RAW_FLOAT_MAX_ERROR))


def case_blend(c):
    """--blend maximum|minimum|average reaches the mapper (both methods) and the reference
    alike: --raw within RAW_FLOAT_MAX_ERROR of each other, no sort (ordering_used "none"),
    and an image that is not the composite one."""
    composite = c.render("reference")[1]
    for blend in ("maximum", "minimum", "average"):
        _, ref_raw, _ = c.render("reference", "--blend", blend)
        check(np.abs(ref_raw.astype(np.float64) - composite).max() > 0.05,
              "--blend %s: the reference's image is the composite one" % blend)
        for method in ("exact", "classic"):
            _, raw, _ = c.render(method, "--blend", blend)
            d = np.abs(raw.astype(np.float64) - ref_raw.astype(np.float64))
            print("--blend %s: largest |%s - reference| RGB %.3e, A %.3e"
                  % (blend, method, d[..., :3].max(), d[..., 3].max()))
            check(d.max() < RAW_FLOAT_MAX_ERROR,
                  "--blend %s, %s: differs by %.3e >= %.1e"
                  % (blend, method, d.max(), RAW_FLOAT_MAX_ERROR))
        proc = c.run("--method", "exact", "--blend", blend, "--frames", 1, "--size", 64, 48,
                     "--output", c.path("blend_frames.png"))
        doc = json.loads(proc.stdout.strip().splitlines()[-1])
        check(doc["blend"] == blend and doc["ordering_used"] == "none"
              and doc["median_s"]["sort"] == 0.0, "--blend %s --frames: %r" % (blend, doc))
    proc = c.run("--blend", "additive")
    check(proc.returncode == 2 and "--blend" in proc.stderr,
          "--blend additive: status %d, %r" % (proc.returncode, proc.stderr))


def case_shade(c):
    """--shade with its coefficients and --light reaches the mapper (both methods) and the
    reference alike: the exact method's --raw within RAW_FLOAT_MAX_ERROR of the reference's,
    the classic method's printed, each lit image not the unlit one; --shade-gradient smoothed
    the same way (exact within RAW_FLOAT_MAX_ERROR, the image not the cell gradient's);
    --frames reports them; bad values are refused."""
    unlit = c.render("reference")[1].astype(np.float64)
    for lights in ((), ("--light", 1, 1, 1), ("--light", 1, 1, 1, "--light", -1, 0.5, 2)):
        args = ("--shade", "--ambient", 0.2, "--diffuse", 0.6, "--specular", 0.5,
                "--specular-power", 20) + lights
        _, ref_raw, _ = c.render("reference", *args)
        ref_raw = ref_raw.astype(np.float64)
        check(np.all(np.isfinite(ref_raw)), "--shade %r: non-finite reference" % (lights,))
        check(np.abs(ref_raw - unlit).max() > 0.05,
              "--shade %r: the reference's image is the unlit one" % (lights,))
        for method in ("exact", "classic"):
            _, raw, _ = c.render(method, *args)
            d = np.abs(raw.astype(np.float64) - ref_raw)
            print("--shade %r: largest |%s - reference| RGB %.3e, A %.3e"
                  % (lights, method, d[..., :3].max(), d[..., 3].max()))
            check(np.all(np.isfinite(raw)), "--shade, %s: non-finite pixels" % method)
            if method == "exact":
                check(d.max() < RAW_FLOAT_MAX_ERROR, "--shade %r, exact: differs by %.3e >= %.1e"
                      % (lights, d.max(), RAW_FLOAT_MAX_ERROR))
    proc = c.run("--method", "exact", "--shade", "--frames", 1, "--size", 64, 48,
                 "--output", c.path("shade_frames.png"))
    doc = json.loads(proc.stdout.strip().splitlines()[-1])
    check(doc["shade"] is True, "--shade --frames: %r" % doc)
    check(doc["shade_gradient"] == "cell", "--shade --frames: shade_gradient %r" % doc)
    # --shade-gradient smoothed reaches the mapper and the reference alike,
    # and changes the image.
    args = ("--shade", "--light", 1, 1, 1, "--shade-gradient")
    _, cell_raw, _ = c.render("reference", *(args + ("cell",)))
    _, ref_raw, _ = c.render("reference", *(args + ("smoothed",)))
    ref_raw = ref_raw.astype(np.float64)
    _, raw, _ = c.render("exact", *(args + ("smoothed",)))
    d = np.abs(raw.astype(np.float64) - ref_raw).max()
    change = np.abs(ref_raw - cell_raw.astype(np.float64)).max()
    print("--shade-gradient smoothed: largest |exact - reference| %.3e; changes the reference "
          "by %.3e" % (d, change))
    check(np.all(np.isfinite(raw)), "--shade-gradient smoothed: non-finite pixels")
    check(d < RAW_FLOAT_MAX_ERROR, "--shade-gradient smoothed, exact: differs by %.3e >= %.1e"
          % (d, RAW_FLOAT_MAX_ERROR))
    check(change > 1.0 / 255.0, "--shade-gradient smoothed: the reference's image is the cell one")
    proc = c.run("--method", "exact", "--shade", "--shade-gradient", "smoothed", "--frames", 1,
                 "--size", 64, 48, "--output", c.path("shade_smoothed_frames.png"))
    doc = json.loads(proc.stdout.strip().splitlines()[-1])
    check(doc["shade_gradient"] == "smoothed", "--shade-gradient --frames: %r" % doc)
    for bad in (("--ambient", 2), ("--specular-power", -1), ("--light", 0, 0, 0),
                ("--light", 1, "x", 2), ("--shade-gradient", "central")):
        proc = c.run("--shade", *bad)
        check(proc.returncode == 2 and bad[0] in proc.stderr,
              "%r: status %d, %r" % (bad, proc.returncode, proc.stderr))


def case_isosurface(c):
    """--isosurface V[:A] and tf.json's "isosurfaces" reach the mapper (both methods) and the
    reference alike: the exact method's --raw within RAW_FLOAT_MAX_ERROR of the reference's,
    the classic method's printed, each image not the plain one; --save-tf writes them back
    (and reading that file gives the same image); NaN is one clear error (status 1); bad
    values are refused (status 2)."""
    plain = c.render("reference")[1].astype(np.float64)
    tf = c.path("iso_tf.json")
    c.run("--save-tf", tf, "--size", 8, 8, "--output", c.path("iso_save.png"))
    doc = json.load(open(tf))
    doc["isosurfaces"] = [[0.3, 0.4, 1.0, 0.3, 0.2]]
    with open(tf, "w") as f:
        json.dump(doc, f)
    args = ("--tf", tf, "--isosurface", "0.55:0.5", "--isosurface", "0.8")
    _, ref_raw, _ = c.render("reference", *args)
    ref_raw = ref_raw.astype(np.float64)
    check(np.abs(ref_raw - plain).max() > 0.05, "--isosurface: the reference's image is the plain one")
    for method in ("exact", "classic"):
        _, raw, _ = c.render(method, *args)
        d = np.abs(raw.astype(np.float64) - ref_raw)
        print("--isosurface: largest |%s - reference| RGB %.3e, A %.3e"
              % (method, d[..., :3].max(), d[..., 3].max()))
        check(np.all(np.isfinite(raw)), "--isosurface, %s: non-finite pixels" % method)
        if method == "exact":
            check(d.max() < RAW_FLOAT_MAX_ERROR, "--isosurface, exact: differs by %.3e >= %.1e"
                  % (d.max(), RAW_FLOAT_MAX_ERROR))
    saved = c.path("iso_saved_tf.json")
    c.run(*args, "--save-tf", saved, "--size", 8, 8, "--output", c.path("iso_save2.png"))
    doc = json.load(open(saved))
    check(len(doc.get("isosurfaces", [])) == 3 and doc["isosurfaces"][1][:2] == [0.55, 0.5],
          "--save-tf: isosurfaces %r" % doc.get("isosurfaces"))
    _, again, _ = c.render("reference", "--tf", saved)
    check(np.abs(again.astype(np.float64) - ref_raw).max() < 1e-6,
          "--save-tf's isosurfaces do not give the same image")
    proc = c.run("--method", "exact", "--isosurface", "nan", "--size", 16, 16,
                 "--output", c.path("iso_nan.png"))
    check(proc.returncode == 1 and "NaN" in proc.stderr and proc.stderr.count("NaN") == 1,
          "--isosurface nan: status %d, %r" % (proc.returncode, proc.stderr))
    for bad in (("--isosurface", "0.5:2"), ("--isosurface", "x"), ("--isosurface", "0.5:")):
        proc = c.run(*bad)
        check(proc.returncode == 2 and bad[0] in proc.stderr,
              "%r: status %d, %r" % (bad, proc.returncode, proc.stderr))
    bad_tf = c.path("iso_bad_tf.json")
    doc["isosurfaces"] = [[0.5, 1.5]]
    with open(bad_tf, "w") as f:
        json.dump(doc, f)
    proc = c.run("--tf", bad_tf)
    check(proc.returncode == 2 and "isosurfaces" in proc.stderr,
          "tf.json isosurfaces [[0.5, 1.5]]: status %d, %r" % (proc.returncode, proc.stderr))


def case_frames(c):
    """--frames re-renders while orbiting; one JSON line on stdout."""
    proc = c.run("--method", "reference", "--frames", 2, "--size", 64, 48, "--output",
                 c.path("frames.png"))
    check(proc.returncode == 0, "--frames with reference failed")
    lines = [line for line in proc.stdout.splitlines() if line.strip()]
    check(len(lines) == 1, "stdout must hold exactly the JSON line, got %d lines" % len(lines))
    doc = json.loads(lines[0])
    check(doc["method"] == "reference" and doc["frames"] == 2 and doc["size"] == [64, 48],
          "unexpected JSON %r" % doc)
    check(doc["tetrahedra"] == 71680 and doc["segments"] > 0, "no segments reported")
    check(doc["median_s"]["total"] > 0, "median total time is 0")
    check("reference:" in proc.stderr, "the progress report is not on stderr")


def case_background_grid(c):
    """--background-grid: the grid is the per-pixel background of the reference."""
    w, h = 100, 70
    tf = c.write_json("transparent.json", TRANSPARENT_TF)
    _, raw, png = c.render("reference", "--tf", tf, "--background-grid", size=(w, h))
    rows = (np.arange(h) % 32 == 16)[:, None]
    cols = (np.arange(w) % 32 == 16)[None, :]
    expected = np.where(rows | cols, 1.0, 0.0)
    for k in range(3):
        check(np.array_equal(raw[..., k], expected), "channel %d is not the grid" % k)
    check(np.all(raw[..., 3] == 0), "a transparent volume has A != 0")
    _, raw, png = c.render("reference", "--background-grid", size=(w, h))
    _, _, exact_png = c.render("exact", "--background-grid", size=(w, h))
    check_reference_outputs(raw, png, None)
    compare("exact against reference over the grid", exact_png, png, 45.0, 3.0 / 255.0)


def case_cell_scalars(c):
    """Cell scalars are averaged to the points of the input, as the mapper does."""
    mesh = c.write("cells.vtk", CUBE_CELL_SCALARS)
    tf = c.write_json("tf.json", CUBE_TF)
    proc, raw, png = c.render("reference", "--input", mesh, "--tf", tf)
    check("cell data" in proc.stderr, "no note about cell data")
    check_reference_outputs(raw, png, (0, 0, 0))
    _, _, exact_png = c.render("exact", "--input", mesh, "--tf", tf)
    compare("exact against reference", exact_png, png, 50.0, 1.0 / 255.0)


def case_components(c):
    """--component K and --component magnitude reach the reference as the mapper."""
    mesh = c.write("vectors.vtk", TINY_VECTORS)
    tf = c.write_json("tf.json", CUBE_TF)
    images = []
    for component in ("1", "magnitude"):
        _, raw, png = c.render("reference", "--input", mesh, "--tf", tf, "--component", component)
        check_reference_outputs(raw, png, (0, 0, 0))
        _, _, exact_png = c.render("exact", "--input", mesh, "--tf", tf, "--component", component)
        compare("component %s: exact against reference" % component, exact_png, png, 50.0,
                1.0 / 255.0)
        images.append(png)
    check(np.abs(images[0].astype(int) - images[1].astype(int)).max() > 10,
          "--component changed nothing")


def case_errors(c):
    """An unknown method names the reference; the reference needs no display."""
    proc = c.run("--method", "nope")
    check(proc.returncode == 2, "unknown method: status %d" % proc.returncode)
    check("reference" in proc.stderr and "classic" in proc.stderr, "the message lacks the methods")
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    proc = c.run("--method", "reference", "--size", 32, 24, "--output", c.path("nodisplay.png"),
                 env=env)
    check(proc.returncode == 0, "the reference failed without a display")


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ptrender", required=True)
    parser.add_argument("--output-dir", required=True)
    parser.add_argument("case", choices=sorted(CASES))
    args = parser.parse_args()
    return run_case(CASES[args.case], args.output_dir, args.case,
                    lambda folder: Context(os.path.abspath(args.ptrender), folder))


if __name__ == "__main__":
    sys.exit(main())
