#!/usr/bin/env python3
"""Non-finite values in the input: the cells they touch are dropped, counted and said once.

usage: TestPTNonFinite.py [--ptrender PATH]

Issue #12 item 5. Before: one NaN scalar made the exact method draw an
opaque black polygon, all-NaN scalars made classic draw an opaque white
cube, an infinite coordinate blanked every method (the camera fitted
infinite bounds), and ptrender built its default transfer function from an
infinite range. Now a tetrahedron with a vertex whose coordinate or scalar
is NaN or infinite is dropped by every method (and by the reference), so:

- the built-in scene with one point's scalar NaN, +inf or -inf, or one
  coordinate +inf, renders (both methods, float images) exactly as the same
  mesh with the cells touching that point removed beforehand (largest
  difference 1e-6), the exact method within 1/255 of the reference (which
  drops the same cells), with GetNumberOfNonFiniteCells() = the number of
  cells touching the point, one warning over two frames, and the input
  untouched;
- the mapper's bounds are the finite points' (ResetCamera frames the star);
- all scalars NaN: nothing drawn, one warning, no error;
- ptrender (--ptrender): an infinite scalar gives a finite default range
  in --save-tf.

Run with /usr/bin/python3 (PYTHONPATH = the build's site-packages) under a
display. Exit status 0 pass, 1 fail.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkUnstructuredGrid
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkVolume, vtkVolumeProperty

import projectedtetra as pt
from projectedtetra.compare import Difference, to_8bit
from projectedtetra.images import grab_rgb, reference_rgba, to_numpy

SIZE = (160, 160)
FAILURES = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        FAILURES.append(what)


def grid_of(points, tets, density):
    """A tetrahedral vtkUnstructuredGrid of numpy points (N x 3), ids (M x 4) and scalars."""
    grid = vtkUnstructuredGrid()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=1))
    grid.SetPoints(vtk_points)
    cells = vtkCellArray()
    offsets = np.arange(0, 4 * len(tets) + 1, 4, dtype=np.int64)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=1),
                  numpy_to_vtkIdTypeArray(np.ascontiguousarray(tets, dtype=np.int64).ravel(),
                                          deep=1))
    grid.SetCells(VTK_TETRA, cells)
    array = numpy_to_vtk(np.ascontiguousarray(density, dtype=np.float64), deep=1)
    array.SetName("density")
    grid.GetPointData().SetScalars(array)
    return grid


class Frame:
    """One window and renderer with the built-in scene's property and camera."""

    def __init__(self, star):
        self.prop = vtkVolumeProperty()
        pt.vtkPTBuiltInScene.ConfigureProperty(self.prop)
        self.background = [0.0, 0.0, 0.0]
        pt.vtkPTBuiltInScene.GetBackground(self.background)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(self.background)
        self.camera = self.renderer.GetActiveCamera()
        pt.vtkPTBuiltInScene.ConfigureCamera(self.camera, star.GetBounds())
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(*SIZE)
        self.window.AddRenderer(self.renderer)

    def render(self, grid, method, frames=2):
        """(float volume image H x W x 4, mapper, warnings, errors) after `frames` frames."""
        mapper = pt.vtkPTVolumeMapper()
        mapper.SetInputData(grid)
        mapper.SetMethod(method)
        mapper.CaptureVolumeImageOn()
        said = {"warnings": [], "errors": []}

        def observer(kind):
            @calldata_type(VTK_STRING)
            def on_event(obj, event, message):
                said[kind].append(str(message))
            return on_event

        mapper.AddObserver(vtkCommand.WarningEvent, observer("warnings"))
        mapper.AddObserver(vtkCommand.ErrorEvent, observer("errors"))
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(self.prop)
        self.renderer.AddVolume(volume)
        for _ in range(frames):
            self.window.Render()
        captured = mapper.GetLastVolumeImage()
        # No image when nothing was left to draw (the frame stops before drawing).
        image = None
        if captured.GetPointData().GetScalars() is not None:
            image = to_numpy(captured).astype(np.float64)
        self.window_rgb = grab_rgb(self.window)
        self.renderer.RemoveVolume(volume)
        mapper.ReleaseGraphicsResources(self.window)
        return image, mapper, said["warnings"], said["errors"]

    def reference(self, grid):
        ref = pt.vtkPTReferenceRenderer()
        ref.SetInputData(grid)
        ref.SetScalarArrayName("density")
        ref.SetVolumeProperty(self.prop)
        ref.SetCamera(self.camera)
        ref.SetSize(*SIZE)
        ref.SetBackground(self.background)
        if ref.Render() != 1:
            return None
        return reference_rgba(ref)


def composite_8bit(rgba, background):
    """A premultiplied float image over the background, 8-bit RGB."""
    return to_8bit(rgba[..., :3] + (1.0 - rgba[..., 3:4]) * np.asarray(background))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ptrender")
    args = parser.parse_args()

    star = pt.vtkPTBuiltInScene.NewMesh()
    points = vtk_to_numpy(star.GetPoints().GetData()).astype(np.float64)
    density = vtk_to_numpy(star.GetPointData().GetArray("density")).astype(np.float64)
    tets = vtk_to_numpy(star.GetCells().GetConnectivityArray()).astype(np.int64).reshape(-1, 4)
    frame = Frame(star)
    # A point in the middle of a lobe, where the star is dense and visible.
    centre = points[np.argmax(density)]
    p = int(np.argmin(np.linalg.norm(points - (centre + [0.3, 0.0, 0.0]), axis=1)))
    touching = np.any(tets == p, axis=1)
    print("point %d (density %.3f) is in %d of the %d tetrahedra"
          % (p, density[p], int(touching.sum()), len(tets)))
    removed = grid_of(points, tets[~touching], density)

    cases = []
    for value in (math.nan, math.inf, -math.inf):
        bad = density.copy()
        bad[p] = value
        cases.append(("scalar %s" % value, grid_of(points, tets, bad)))
    moved = points.copy()
    moved[p, 1] = math.inf
    cases.append(("coordinate inf", grid_of(moved, tets, density)))

    for method, name in ((pt.vtkPTVolumeMapper.CLASSIC, "classic"),
                         (pt.vtkPTVolumeMapper.EXACT, "exact")):
        expected, _, _, _ = frame.render(removed, method)
        check(expected[..., 3].max() > 0.5, "%s: the star without the point's cells is drawn" % name)
        for label, grid in cases:
            before = vtk_to_numpy(grid.GetPointData().GetScalars()).copy()
            mtime = grid.GetMTime()
            image, mapper, warnings, errors = frame.render(grid, method)
            difference = float(np.abs(image - expected).max())
            print("%s, %s: %d non-finite cells, %d warning(s), %d error(s), largest difference "
                  "%.2e" % (name, label, mapper.GetNumberOfNonFiniteCells(), len(warnings),
                            len(errors), difference))
            check(mapper.GetNumberOfNonFiniteCells() == int(touching.sum()),
                  "%s, %s: the cells touching the point are counted" % (name, label))
            check(len(warnings) == 1 and "non-finite" in warnings[0] and not errors,
                  "%s, %s: one warning over two frames, no error" % (name, label))
            check(difference <= 1e-6,
                  "%s, %s: the image of the mesh without those cells" % (name, label))
            bounds = mapper.GetBounds()
            check(all(math.isfinite(b) for b in bounds),
                  "%s, %s: finite bounds %s" % (name, label, tuple(round(b, 3) for b in bounds)))
            after = vtk_to_numpy(grid.GetPointData().GetScalars())
            check(grid.GetMTime() == mtime and np.array_equal(before, after, equal_nan=True),
                  "%s, %s: the input is untouched" % (name, label))

    # The exact method against the reference, which drops the same cells.
    exact, _, _, _ = frame.render(cases[0][1], pt.vtkPTVolumeMapper.EXACT)
    reference = frame.reference(cases[0][1])
    check(reference is not None, "the reference renders the NaN scene")
    if reference is not None:
        d = Difference(composite_8bit(exact, frame.background),
                       to_8bit(reference[..., :3]))
        print("exact against the reference, NaN scalar: PSNR %.2f dB, largest %.0f/255"
              % (d.psnr, 255 * d.max))
        check(d.psnr >= 50.0 and d.max < 2.0 / 255.0, "exact matches the reference")

    # All scalars NaN: nothing to draw, said once, no error.
    nan_everywhere = grid_of(points, tets, np.full_like(density, math.nan))
    for method, name in ((pt.vtkPTVolumeMapper.CLASSIC, "classic"),
                         (pt.vtkPTVolumeMapper.EXACT, "exact")):
        image, mapper, warnings, errors = frame.render(nan_everywhere, method)
        blank = (image is None or float(np.abs(image).max()) == 0.0) and \
            int(frame.window_rgb.max()) == int(round(255 * max(frame.background)))
        print("%s, all scalars NaN: %d non-finite cells, %d warning(s), %d error(s)"
              % (name, mapper.GetNumberOfNonFiniteCells(), len(warnings), len(errors)))
        check(blank and mapper.GetNumberOfNonFiniteCells() == len(tets) and len(warnings) == 1
              and not errors, "%s, all scalars NaN: nothing drawn, one warning, no error" % name)

    # ptrender's default transfer function over the finite range.
    if args.ptrender:
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "inf.vtu")
            writer = vtkXMLUnstructuredGridWriter()
            writer.SetFileName(path)
            writer.SetInputData(cases[1][1])
            writer.Write()
            tf_path = os.path.join(tmp, "tf.json")
            run = subprocess.run([args.ptrender, "--input", path, "--size", "64", "64",
                                  "--output", os.path.join(tmp, "out.png"), "--save-tf", tf_path],
                                 capture_output=True, text=True)
            print(run.stderr.strip())
            ok = run.returncode == 0 and os.path.exists(tf_path)
            if ok:
                with open(tf_path) as f:
                    text = f.read()
                doc = json.loads(text)
                xs = [node[0] for node in doc["opacity"]]
                ok = "null" not in text and all(math.isfinite(x) for x in xs) and \
                    abs(min(xs) - density.min()) < 1e-6 and abs(max(xs) - density.max()) < 1e-6
            check(ok, "ptrender: an infinite scalar leaves the default range finite")

    print("TestPTNonFinite: %d failure(s)" % len(FAILURES))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
