"""Automatic ordering's verified MPVO order: exact without the A-buffer every frame.

Automatic ordering draws a non-convex (or cyclic) mesh in MPVO(NC) order with
a per-pixel check, in the same pass, that every fragment lies in front of
all its pixel composited before it, and draws again through the
order-independent A-buffer only the box around the pixels where the check
counts violations.

Constructed meshes where MPVONC is known to be wrong (a U with a body in its
mouth, two interlocking C shapes, a view along a concavity; after Williams
1992 and Cook et al. 2004), both methods. Asserted:
  - the case is one: on at least one of its views MPVO's image differs from
    the A-buffer's by more than 1/255;
  - (a) wherever it does, the check counts violations, so that the A-buffer
    draws (ordering used: order-independent);
  - (b) on every view automatic's float image (CaptureVolumeImage) equals
    the A-buffer's within 1/255;
  - (c) a frame with violations reports the part of its image the A-buffer
    drew (GetLastABufferRegion), a box inside the image holding every
    violation; at least one view is repaired in a box smaller than the
    image (the rest kept as checked), and (b) holds there too.
An A-buffer over its budget (1 MiB): the frame that overflows warns and is
drawn in MPVO order (reported as such, GetLastFrameFellBack), the next
frames of the same mesh, size and budget go to MPVO order without trying the
lists (no warning), and a larger budget gets the A-buffer back at once.
Real non-convex meshes of PT_DATA_DIR (spx, fertility, screw, casting,
bluntfin, comb; each skipped with a message when absent), both methods, one
view: automatic equals the A-buffer within 1/255; printed: whether the order
was verified and how many violations the check counted.
The constructed views again nearly opaque, exact: with early ray termination
(front to back, saturated pixels skipped, where the context has framebuffer
fetch) (b) holds too, and fragments are skipped.
The check needs a context that runs a pixel's fragments in primitive order
(framebuffer fetch, fragment shader interlock, or llvmpipe); elsewhere
automatic keeps the A-buffer, which (b) still asserts.
"""
import argparse
import math
import os
import sys

import numpy as np

import projectedtetra as pt
from projectedtetra.images import to_numpy
from projectedtetra.scene import read_dataset, tetrahedra
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkImageData, vtkPiecewiseFunction, vtkUnstructuredGrid
from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow, vtkVolume,
                                         vtkVolumeProperty)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)

M = pt.vtkPTVolumeMapper
TOLERANCE = 1.0 / 255 + 1e-9
failures = []
repaired_in_box = []  # views whose violations the A-buffer repaired in a box smaller than the image


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def box(origin, size, dims, field):
    """A box as image data split into tetrahedra, with a point field f."""
    image = vtkImageData()
    image.SetDimensions(*dims)
    image.SetOrigin(*origin)
    image.SetSpacing(*[s / (d - 1) for s, d in zip(size, dims)])
    values = vtkFloatArray()
    values.SetName("f")
    for k in range(dims[2]):
        for j in range(dims[1]):
            for i in range(dims[0]):
                values.InsertNextValue(field(*image.GetPoint(image.ComputePointId([i, j, k]))))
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


def field(x, y, z):
    return 0.5 + 0.3 * math.sin(1.3 * x + 0.7 * y) + 0.2 * math.cos(0.9 * z)


def u_with_body(dims=(2, 2, 2)):
    """A U (two arms joined at the bottom, the mouth open to +y) with a box
    in its mouth, between the arms: coarse cells, so that the centroids the
    non-convex heuristic orders by lie far from where the bodies hide each other."""
    return append(
        box((0, 0, 0), (1, 4, 1), dims, field),
        box((1, 0, 0), (2, 1, 1), dims, field),
        box((3, 0, 0), (1, 4, 1), dims, field),
        box((1.3, 1.6, 0.1), (1.4, 1.8, 0.8), dims, field))


def c_shape(origin, axes, dims=(2, 2, 2)):
    """A C of three bars in the plane of axes (a, b): bars along a at b = 0 and
    b = 3, joined by a bar along b at a = 0; the third axis is the thickness."""
    a, b = axes
    c = 3 - a - b
    def bar(lo, size):
        o = [0.0, 0.0, 0.0]
        s = [0.0, 0.0, 0.0]
        for axis, (l, w) in zip((a, b, c), zip(lo, size)):
            o[axis] = origin[axis] + l
            s[axis] = w
        return box(o, s, dims, field)
    return append(bar((0, 0, 0), (4, 1, 1)), bar((0, 3, 0), (4, 1, 1)), bar((0, 1, 0), (1, 2, 1)))


def interlocking_cs():
    """Two C shapes hooked into each other like chain links, in perpendicular planes."""
    return append(c_shape((0, 0, 0), (0, 1)), c_shape((2.5, 1.5, -1.5), (0, 2)))


def concavity(dims=(2, 2, 2)):
    """A comb of three teeth on a back plate: one connected mesh whose rays,
    seen along the gaps between the teeth, leave it and enter it again."""
    parts = [box((0, 0, 0), (7, 1, 1), dims, field)]
    for i in range(3):
        parts.append(box((2.5 * i, 1, 0), (1, 4, 1), dims, field))
    return append(*parts)


def transfer_function(mesh, opacity=(0.15, 0.85), units=6.0):
    lo, hi = mesh.GetPointData().GetScalars().GetRange()
    color = vtkColorTransferFunction()
    color.AddRGBPoint(lo, 0.1, 0.2, 0.9)
    color.AddRGBPoint(0.5 * (lo + hi), 0.9, 0.2, 0.3)
    color.AddRGBPoint(hi, 1.0, 0.9, 0.4)
    alpha = vtkPiecewiseFunction()
    alpha.AddPoint(lo, opacity[0])
    alpha.AddPoint(hi, opacity[1])
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(alpha)
    b = mesh.GetBounds()
    prop.SetScalarOpacityUnitDistance(math.dist(b[0::2], b[1::2]) / units)
    return prop


class View:
    """One window and camera for a mesh seen from a direction; renders each
    method and ordering with a mapper of its own, returning the float image."""

    def __init__(self, mesh, direction, size, prop=None):
        self.mesh = mesh
        self.prop = prop or transfer_function(mesh)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(0, 0, 0)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(size, size)
        self.window.AddRenderer(self.renderer)
        b = mesh.GetBounds()
        center = [0.5 * (b[2 * i] + b[2 * i + 1]) for i in range(3)]
        radius = 0.5 * math.dist(b[0::2], b[1::2])
        d = np.array(direction, dtype=float)
        d /= np.linalg.norm(d)
        distance = 2.6 * radius
        camera = self.renderer.GetActiveCamera()
        camera.SetFocalPoint(*center)
        camera.SetPosition(*(np.array(center) + distance * d))
        camera.SetViewUp(*((0, 1, 0) if abs(d[1]) < 0.9 else (1, 0, 0)))
        camera.SetViewAngle(30)
        camera.SetClippingRange(distance - 1.5 * radius, distance + 1.5 * radius)

    def render(self, method, ordering):
        mapper = M()
        mapper.SetInputData(self.mesh)
        mapper.SetMethod(method)
        mapper.SetOrdering(ordering)
        mapper.CaptureVolumeImageOn()
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(self.prop)
        self.renderer.RemoveAllViewProps()
        self.renderer.AddVolume(volume)
        self.window.Render()
        # The A-buffer starts small and grows from the last frame's count.
        for _ in range(3):
            if not mapper.GetLastFrameFellBack():
                break
            self.window.Render()
        image = to_numpy(mapper.GetLastVolumeImage()).astype(np.float64)
        self.renderer.RemoveAllViewProps()
        return image, mapper

    def close(self):
        self.window.Finalize()


def compare(name, view, method):
    """Renders with mpvo, the A-buffer and automatic; returns (|mpvo - A-buffer|, automatic's mapper)."""
    label = "%s, %s" % (name, M.GetMethodName(method))
    oit, oit_mapper = view.render(method, M.ORDERING_ORDER_INDEPENDENT)
    check(oit_mapper.GetLastOrderingUsed() == M.ORDERING_ORDER_INDEPENDENT and oit.max() > 0.05,
          label + ": the A-buffer draws a visible image")
    mpvo, _ = view.render(method, M.ORDERING_MPVO)
    auto, automatic = view.render(method, M.ORDERING_AUTOMATIC)
    d_mpvo = np.abs(mpvo - oit).max()
    d_auto = np.abs(auto - oit).max()
    region = automatic.GetLastABufferRegion()
    print("      %s: max |mpvo - A-buffer| %.4f; automatic: verified %s, %d violations, used %s, "
          "A-buffer region %s, max |automatic - A-buffer| %.5f"
          % (label, d_mpvo, automatic.GetLastOrderVerified(), automatic.GetLastNumberOfOrderViolations(),
             M.GetOrderingName(automatic.GetLastOrderingUsed()), region, d_auto))
    if automatic.GetLastOrderingUsed() == M.ORDERING_ORDER_INDEPENDENT:
        w, h = view.window.GetSize()
        check(region[2] > 0 and region[3] > 0 and region[0] >= 0 and region[1] >= 0 and
              region[0] + region[2] <= w and region[1] + region[3] <= h,
              label + ": the A-buffer's region is a box inside the image")
        if region[2] * region[3] < w * h:
            repaired_in_box.append(label)
    check(d_auto <= TOLERANCE, label + ": automatic's image equals the A-buffer's (max 1/255)")
    if automatic.GetLastOrderVerified():
        check(automatic.GetLastOrderingUsed() == M.ORDERING_MPVO and
              automatic.GetLastNumberOfOrderViolations() == 0,
              label + ": a verified frame is drawn in MPVO order without violations")
    return d_mpvo, automatic


def overflow(mesh, size):
    """The A-buffer over its budget, frame after frame (see the docstring)."""
    from vtkmodules.vtkCommonCore import vtkCommand
    view = View(mesh, (0.35, 0.5, 1), size)
    mapper = M()
    mapper.SetInputData(mesh)
    mapper.SetOrdering(M.ORDERING_ORDER_INDEPENDENT)
    mapper.SetABufferMemoryBudget(1)  # 32,768 fragments: far fewer than the view needs
    warnings = []
    mapper.AddObserver(vtkCommand.WarningEvent, lambda *a: warnings.append(1))
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(view.prop)
    view.renderer.AddVolume(volume)
    frames = []
    for _ in range(4):
        before = len(warnings)
        view.window.Render()
        frames.append((mapper.GetLastFrameFellBack(), mapper.GetLastOrderingUsed(), len(warnings) - before))
    print("      overflow frames (fell back, ordering used, warnings): %s" % frames)
    check(all(f[0] and f[1] == M.ORDERING_MPVO for f in frames),
          "over budget: every frame drawn in MPVO order and reported so")
    check(frames[0][2] == 1 and all(f[2] == 0 for f in frames[1:]),
          "over budget: the first frame warns, the next ones do not try the A-buffer again")
    mapper.SetABufferMemoryBudget(512)
    view.window.Render()
    check(not mapper.GetLastFrameFellBack() and mapper.GetLastOrderingUsed() == M.ORDERING_ORDER_INDEPENDENT,
          "a budget that fits: the A-buffer draws the next frame")
    view.renderer.RemoveAllViewProps()
    view.close()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--data", default=os.environ.get("PT_DATA_DIR", ""))
    parser.add_argument("--size", type=int, default=128)
    args = parser.parse_args()

    constructed = [
        ("U with a body in its mouth", u_with_body(),
         [(0.35, 0.5, 1), (-0.4, 0.6, 1), (0.6, -0.3, 1), (0.2, 1, 0.6)]),
        ("interlocking C shapes", interlocking_cs(),
         [(0.3, 0.4, 1), (1, 0.3, 0.4), (-0.5, 1, 0.3), (0.6, -0.6, 1)]),
        ("view along a concavity", concavity(),
         [(0.25, 1, 0.5), (-0.3, 1, 0.35), (0.5, 0.8, 1), (0.1, 0.3, 1)]),
    ]
    for name, mesh, directions in constructed:
        for method in (M.CLASSIC, M.EXACT):
            wrong = 0
            for direction in directions:
                view = View(mesh, direction, args.size)
                label = "%s from %s" % (name, direction)
                d_mpvo, automatic = compare(label, view, method)
                view.close()
                if d_mpvo > TOLERANCE:
                    wrong += 1
                    check(automatic.GetLastNumberOfOrderViolations() > 0 and
                          automatic.GetLastOrderingUsed() == M.ORDERING_ORDER_INDEPENDENT,
                          "%s, %s: MPVO is wrong here, the check counts violations and the "
                          "A-buffer draws" % (label, M.GetMethodName(method)))
            check(wrong > 0, "%s, %s: MPVONC is wrong on %d of its %d views (a case where it fails)"
                  % (name, M.GetMethodName(method), wrong, len(directions)))

    print("      repaired in a box smaller than the image: %d views" % len(repaired_in_box))
    check(len(repaired_in_box) > 0, "(c) some views are repaired in a box, the rest of the image as checked")

    # Early ray termination within the check (ptEarlyRayTermination.h): the
    # same views nearly opaque, exact, drawn front to back where the context
    # can; a fragment skipped on a saturated pixel must not hide one out of
    # order, so (b) must hold here too.
    skipped, front_to_back = 0, 0
    for name, mesh, directions in constructed:
        prop = transfer_function(mesh, (0.9, 0.99), 60.0)
        for direction in directions:
            view = View(mesh, direction, args.size, prop)
            _, automatic = compare("%s from %s, nearly opaque" % (name, direction), view, M.EXACT)
            skipped += automatic.GetNumberOfSaturatedFragments()
            front_to_back += automatic.GetLastFrontToBack()
            view.close()
    print("      nearly opaque views: %d drawn front to back, %d saturated fragments skipped"
          % (front_to_back, skipped))
    check(front_to_back == 0 or skipped > 0,
          "nearly opaque views drawn front to back skip saturated fragments")

    overflow(constructed[0][1], 2 * args.size)

    real = [("spx.vtk", None), ("fertility_ftetwild.vtu", "heat"), ("screw_gmsh.vtu", "wave"),
            ("casting_tetgen.vtu", "heat"), ("bluntfin_tets_merged.vtu", "Density"),
            ("comb_tets_merged.vtu", "Density")]
    for filename, array in real:
        path = os.path.join(args.data, filename)
        if not os.path.exists(path):
            print("skip  %s: not found in --data %r" % (filename, args.data))
            continue
        mesh = read_dataset(path)
        if array:
            mesh.GetPointData().SetActiveScalars(array)
        if mesh.GetCellType(0) != VTK_TETRA:
            mesh = tetrahedra(mesh)
        view = View(mesh, (1, 0.6, 0.4), 2 * args.size, transfer_function(mesh, (0.05, 0.6)))
        for method in (M.CLASSIC, M.EXACT):
            compare(filename, view, method)
        view.close()

    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
