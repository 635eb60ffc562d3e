"""Visibility orderings rendered: where no cell order is right, the A-buffer is.

For meshes built here (two bodies one behind the other, a U shape, a twisted
ring whose shared faces form a visibility cycle) and the real non-convex
meshes of ../shared/data (spx, torus, fertility, casting, screw, impeller;
skipped with a message when absent), the exact method is rendered with each
ordering. Asserted: MPVO's image equals the order-independent (A-buffer)
image where MPVO is exact or its non-convex heuristic holds (max 1/255);
the automatic ordering picks the A-buffer for non-convex or cyclic meshes;
on the cycle the MPVO sort terminates and reports the cells in cycles, and
the A-buffer image matches the exact CPU reference (max error < 2/255).
Printed: the centroid order's error against the A-buffer.
"""
import argparse
import math
import os
import sys

import numpy as np

import projectedtetra as pt
from projectedtetra.compare import to_8bit
from projectedtetra.images import reference_rgba, to_numpy
from projectedtetra.scene import read_dataset, tetrahedra
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkImageData, vtkPiecewiseFunction, vtkUnstructuredGrid
from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow, vtkVolume,
                                         vtkVolumeProperty, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)

SIZE = 160
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def box_tets(origin, size, dims, field):
    """A box as image data split by vtkPTTetrahedralize, with a point field."""
    image = vtkImageData()
    image.SetDimensions(*dims)
    image.SetOrigin(*origin)
    image.SetSpacing(*[s / (d - 1) for s, d in zip(size, dims)])
    values = vtkFloatArray()
    values.SetName("f")
    for k in range(dims[2]):
        for j in range(dims[1]):
            for i in range(dims[0]):
                p = image.GetPoint(image.ComputePointId([i, j, k]))
                values.InsertNextValue(field(*p))
    image.GetPointData().SetScalars(values)
    return tetrahedra(image)


def append(*grids):
    a = vtkAppendFilter()
    for g in grids:
        a.AddInputData(g)
    a.MergePointsOn()
    a.Update()
    out = vtkUnstructuredGrid()
    out.ShallowCopy(a.GetOutput())
    return out


def twisted_ring(segments=8, radius=4.0, tilt=0.6):
    """Prisms around the z axis, each tilted so that, seen from above, every
    prism's shared faces put it behind the next: a cycle of the behind relation."""
    section = [(radius + 1, -0.5), (radius - 1, -0.5), (radius, 1.0)]
    points = vtkPoints()
    scalars = vtkFloatArray()
    scalars.SetName("f")
    for i in range(segments):
        theta = 2 * math.pi * i / segments
        for r, z in section:
            a = theta + z * math.tan(tilt) / r
            points.InsertNextPoint(r * math.cos(a), r * math.sin(a), z)
            scalars.InsertNextValue(0.5 + 0.5 * math.sin(3 * theta) + 0.25 * z)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)
    for i in range(segments):
        A, B, C = 3 * i, 3 * i + 1, 3 * i + 2
        j = (i + 1) % segments
        a, b, c = 3 * j, 3 * j + 1, 3 * j + 2
        for tet in ((A, B, C, c), (A, B, c, b), (A, b, c, a)):
            grid.InsertNextCell(VTK_TETRA, 4, tet)
    grid.GetPointData().SetScalars(scalars)
    return grid


def transfer_function(mesh):
    lo, hi = mesh.GetPointData().GetScalars().GetRange()
    color = vtkColorTransferFunction()
    color.AddRGBPoint(lo, 0.1, 0.2, 0.9)
    color.AddRGBPoint(0.5 * (lo + hi), 0.9, 0.2, 0.3)
    color.AddRGBPoint(hi, 1.0, 0.9, 0.4)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(lo, 0.1)
    opacity.AddPoint(hi, 0.8)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    b = mesh.GetBounds()
    prop.SetScalarOpacityUnitDistance(math.dist(b[0::2], b[1::2]) / 15.0)
    return prop


def set_camera(camera, mesh, view):
    b = mesh.GetBounds()
    center = [0.5 * (b[2 * i] + b[2 * i + 1]) for i in range(3)]
    radius = 0.5 * math.dist(b[0::2], b[1::2])
    direction = np.array(view, dtype=float)
    direction /= np.linalg.norm(direction)
    distance = 2.6 * radius
    camera.SetFocalPoint(*center)
    camera.SetPosition(*(np.array(center) + distance * direction))
    camera.SetViewUp(*((0, 1, 0) if abs(direction[1]) < 0.9 else (1, 0, 0)))
    camera.SetViewAngle(30)
    camera.SetClippingRange(distance - 1.5 * radius, distance + 1.5 * radius)


def render(mesh, ordering, view):
    mapper = pt.vtkPTVolumeMapper()
    mapper.SetInputData(mesh)
    mapper.SetMethodToExact()
    mapper.SetOrdering(ordering)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(transfer_function(mesh))
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetBackground(0, 0, 0)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(SIZE, SIZE)
    window.AddRenderer(renderer)
    set_camera(renderer.GetActiveCamera(), mesh, view)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    image = to_numpy(grab.GetOutput())[..., :3] / 255.0
    return image, mapper, renderer.GetActiveCamera(), volume.GetProperty()


def reference(mesh, camera, prop):
    ref = pt.vtkPTReferenceRenderer()
    ref.SetInputData(mesh)
    ref.SetScalarArrayName(mesh.GetPointData().GetScalars().GetName())
    ref.SetVolumeProperty(prop)
    ref.SetCamera(camera)
    ref.SetSize(SIZE, SIZE)
    ref.SetBackground(0, 0, 0)
    if not ref.Render():
        return None
    # The 8-bit steps in float32, as the float32 image rounded and divided by 255 gave them.
    return to_8bit(reference_rgba(ref)[..., :3]).astype(np.float32) / 255


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--data", default=os.environ.get("PT_DATA_DIR", ""))
    args = parser.parse_args()
    Ordering = pt.vtkPTVolumeMapper
    meshes = [
        ("two bodies along the view", append(
            box_tets((0, 0, 0), (1, 1, 1), (4, 4, 4), lambda x, y, z: x + y),
            box_tets((0.2, 0.1, 2.5), (1, 1, 1), (4, 4, 4), lambda x, y, z: 2 - x)), [(0, 0, 1), (0.1, 0.2, 1)]),
        ("U shape", append(
            box_tets((0, 0, 0), (1, 3, 1), (3, 7, 3), lambda x, y, z: y / 3),
            box_tets((1, 0, 0), (1, 1, 1), (3, 3, 3), lambda x, y, z: y / 3),
            box_tets((2, 0, 0), (1, 3, 1), (3, 7, 3), lambda x, y, z: y / 3)), [(1, 0.2, 0.3), (0.2, 1, 0.3)]),
    ]
    real = [("spx.vtk", None, 2), ("torus.vtk", None, 2), ("fertility_ftetwild.vtu", "heat", 1),
            ("casting_tetgen.vtu", "heat", 1), ("screw_gmsh.vtu", "wave", 1),
            ("impeller_stresstest_out.vtu", "wave", 1)]
    for name, array, nviews in real:
        path = os.path.join(args.data, name)
        if not os.path.exists(path):
            print("skip  %s: not found in --data %r" % (name, args.data))
            continue
        mesh = read_dataset(path)
        if array:
            mesh.GetPointData().SetActiveScalars(array)
        if mesh.GetCellType(0) != VTK_TETRA:  # the impeller is hexahedral
            mesh = tetrahedra(mesh)
        meshes.append((name, mesh, [(1, 0.6, 0.4), (-0.3, 1, 0.2)][:nviews]))

    for name, mesh, views in meshes:
        for view in views:
            what = "%s from %s" % (name, view)
            oit, mapper, _, _ = render(mesh, Ordering.ORDERING_ORDER_INDEPENDENT, view)
            check(oit.max() > 0.05, what + ": the A-buffer image is not empty")
            mpvo, _, _, _ = render(mesh, Ordering.ORDERING_MPVO, view)
            centroid, _, _, _ = render(mesh, Ordering.ORDERING_CENTROID, view)
            auto, automatic, _, _ = render(mesh, Ordering.ORDERING_AUTOMATIC, view)
            d_mpvo = np.abs(mpvo - oit).max()
            d_centroid = np.abs(centroid - oit).max()
            print("      %s: max |mpvo - A-buffer| %.4f, max |centroid - A-buffer| %.4f, automatic used %s"
                  % (what, d_mpvo, d_centroid, Ordering.GetOrderingName(automatic.GetLastOrderingUsed())))
            check(d_mpvo <= 1.0 / 255 + 1e-9, what + ": MPVO's image equals the A-buffer's (max 1/255)")
            check(np.abs(auto - oit).max() <= 1.0 / 255 + 1e-9, what + ": automatic ordering gives the right image")

    # The cycle: MPVO terminates and reports it; the A-buffer is right.
    ring = twisted_ring()
    view = (0.05, 0.1, 1)
    mpvo, mapper, _, _ = render(ring, Ordering.ORDERING_MPVO, view)
    cycles = mapper.GetLastNumberOfCellsInCycles()
    check(cycles > 0, "twisted ring: MPVO reports %d cells in cycles" % cycles)
    auto, automatic, _, _ = render(ring, Ordering.ORDERING_AUTOMATIC, view)
    check(automatic.GetLastOrderingUsed() == Ordering.ORDERING_ORDER_INDEPENDENT,
          "twisted ring: automatic ordering uses the A-buffer (used %s)"
          % Ordering.GetOrderingName(automatic.GetLastOrderingUsed()))
    oit, _, camera, prop = render(ring, Ordering.ORDERING_ORDER_INDEPENDENT, view)
    exact = reference(ring, camera, prop)
    check(exact is not None, "twisted ring: the reference renders")
    if exact is not None:
        e_oit = np.abs(oit - exact).max()
        e_mpvo = np.abs(mpvo - exact).max()
        print("      twisted ring: max error vs reference: A-buffer %.4f, MPVO (cycle broken) %.4f" % (e_oit, e_mpvo))
        check(e_oit < 2.0 / 255, "twisted ring: the A-buffer image matches the reference (max < 2/255)")

    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
