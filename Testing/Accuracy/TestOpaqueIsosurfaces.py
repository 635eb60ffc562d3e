#!/usr/bin/env python3
"""Opaque isosurfaces (opacity 1) against vtkContourFilter's surfaces drawn by VTK.

usage: TestOpaqueIsosurfaces.py --output-dir DIR [--data-dir DIR] SCENE

An isosurface of opacity 1 in a transparent volume is the classic
isosurface rendering: it must show what VTK shows of the surface that
vtkContourFilter extracts from the same mesh. Two nested opaque isosurfaces
(at 0.35 and 0.6 of the scalar range, flat red and flat green, the volume's
opacity 0 everywhere) are rendered by vtkPTVolumeMapper (exact and classic)
and, as vtkContourFilter's polygons coloured by value with lighting off, by
vtkPolyDataMapper, in windows of the same size and camera, no
multisampling, the near clipping plane through the focal point (the
outer surface cut open, the inner one seen through the cut). Each pixel is labelled background, red or green (the
nearest of the three colours); a pixel whose labels differ must have the
other image's label within one pixel (its 3 x 3 neighbourhood), both ways:
the surfaces and their occlusion of each other agree to one pixel. The
count of pixels off by more than one pixel must be 0 (asserted), each
label must cover at least 200 pixels in VTK's image. SCENE: builtin, or
fertility (PT_DATA_DIR/fertility_ftetwild.vtu, heat; skip, status 125, when
absent). Images go to DIR/opaque_isosurfaces/SCENE/.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import TestAccuracy as ta  # noqa: E402

FRACTIONS = (0.35, 0.6)
COLORS = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0))


def labels(rgb, background):
    """0 background, 1 the first colour, 2 the second: the nearest of the three."""
    palette = np.array([np.asarray(background) * 255.0] + [np.asarray(c) * 255.0 for c in COLORS])
    d = ((rgb[..., None, :3].astype(np.float64) - palette[None, None]) ** 2).sum(axis=-1)
    return d.argmin(axis=-1)


def off_by_more_than_one(a, b):
    """Pixels of a whose label is nowhere in b's 3 x 3 neighbourhood."""
    h, w = a.shape
    padded = np.pad(b, 1, mode="edge")
    found = np.zeros(a.shape, dtype=bool)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            found |= padded[1 + dy:1 + dy + h, 1 + dx:1 + dx + w] == a
    return ~found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output-dir", required=True)
    parser.add_argument("--data-dir", default=os.environ.get("PT_DATA_DIR", ""))
    parser.add_argument("scene", choices=("builtin", "fertility"))
    args = parser.parse_args()
    ta.import_vtk()
    pt, vtk, M = ta.pt, ta.vtk, ta.pt.vtkPTVolumeMapper
    from vtkmodules.vtkFiltersCore import vtkContourFilter
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction
    scene = ta.SCENES[args.scene](args)
    out_dir = os.path.join(args.output_dir, "opaque_isosurfaces", scene.name)
    os.makedirs(out_dir, exist_ok=True)
    lo, hi = scene.mesh.GetPointData().GetArray(scene.array).GetRange()
    values = [lo + f * (hi - lo) for f in FRACTIONS]
    # The volume itself transparent: only the surfaces show.
    scene.prop.GetScalarOpacity(0).RemoveAllPoints()
    scene.prop.GetScalarOpacity(0).AddPoint(lo, 0.0)
    scene.prop.GetScalarOpacity(0).AddPoint(hi, 0.0)
    tf = {"isosurfaces": [[v, 1.0] + list(c) for v, c in zip(values, COLORS)]}
    # The near plane through the focal point cuts the outer surface open,
    # so that the inner one shows where it is cut (VTK clips its polygons
    # there, the mapper its rays).
    near, far = scene.camera.GetClippingRange()
    scene.camera.SetClippingRange(scene.camera.GetDistance(), far)
    print("scene %s: %d x %d, %d tetrahedra, opaque isosurfaces at %s"
          % (scene.name, scene.size[0], scene.size[1], scene.mesh.GetNumberOfCells(), values))

    # VTK: vtkContourFilter's polygons, flat colours by value.
    contour = vtkContourFilter()
    contour.SetInputData(scene.mesh)
    contour.SetInputArrayToProcess(0, 0, 0, 0, scene.array)
    for i, v in enumerate(values):
        contour.SetValue(i, v)
    contour.ComputeScalarsOn()
    contour.Update()
    surface = contour.GetOutput()
    ta.check(surface.GetNumberOfCells() > 0, "vtkContourFilter found no surface")
    lut = vtkColorTransferFunction()
    for v, c in zip(values, COLORS):
        lut.AddRGBPoint(v, *c)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(surface)
    mapper.SetLookupTable(lut)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray(scene.array)
    mapper.SetColorModeToMapScalars()
    mapper.ScalarVisibilityOn()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().LightingOff()
    renderer, window = ta.make_window(scene)
    renderer.AddActor(actor)
    window.Render()
    vtk_rgb = pt.images.grab_rgb(window)
    window.Finalize()
    pt.images.write_png(os.path.join(out_dir, "vtkContourFilter.png"), vtk_rgb)
    vtk_labels = labels(vtk_rgb, scene.background)
    counts = [int((vtk_labels == k).sum()) for k in (1, 2)]
    print("  vtkContourFilter: %d polygons; %d red, %d green pixels"
          % (surface.GetNumberOfCells(), counts[0], counts[1]))
    failures = []
    if min(counts) < 200:
        failures.append("VTK's image shows too little of the surfaces: %s" % counts)

    for method in (M.EXACT, M.CLASSIC):
        name = M.GetMethodName(method)
        ours = ta.pt_mapper(scene, method)
        pt.scene.apply_isosurfaces(tf, scene.prop, ours)
        rgb, seconds, _ = ta.render_volume(scene, ours, name)
        pt.images.write_png(os.path.join(out_dir, name + ".png"), rgb)
        ours_labels = labels(rgb, scene.background)
        differ = int((ours_labels != vtk_labels).sum())
        far = int((off_by_more_than_one(ours_labels, vtk_labels)
                   | off_by_more_than_one(vtk_labels, ours_labels)).sum())
        print("  %-8s labels differ at %d pixels, %d of them by more than one pixel [%.3f s]"
              % (name, differ, far, seconds))
        if far:
            failures.append("%s: %d pixels more than one pixel from VTK's surfaces" % (name, far))
    return ta.finish(failures)


if __name__ == "__main__":
    sys.exit(main())
