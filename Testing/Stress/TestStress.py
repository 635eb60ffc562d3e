#!/usr/bin/env python3
"""Stress suite (issue #12): generated hard inputs, every method against the reference or an error.

usage: TestStress.py --output-dir DIR [--size W H] [--list] GROUP [CASE ...]

Every input is generated here (nothing big is stored): small tetrahedral
grids (vtkImageData tetrahedralized by vtkPTTetrahedralize, the project's
filter) with an analytic scalar, then made hard in one way per case. GROUP
is one of:
  values    NaN and infinite scalars and coordinates, all scalars NaN,
            scalars 1e4 + 1e-3 s, 1e300 s, 1e-300 s, float32 near its limit,
            a mesh translated 1e6 away (camera too), a mesh 1e-6 in size
  ids       a point id out of range, negative, 2^40; a scalar array shorter
            than the points; a hexahedron with a bad id; a cell of the wrong
            size; no cells; points but no cells
  cells     degenerate cells: zero volume (coplanar, repeated vertex),
            needles, caps, slivers, among ordinary cells; a rectilinear grid
            with a repeated coordinate (zero-thickness cells); 2-D cells mixed in
  cameras   eye on a vertex of the mesh (inside) and on a boundary vertex,
            on a face plane (outside and inside), camera inside, 1e6 away
            zoomed to fit (perspective and parallel), view angles 120, 150, 170
  clipping  near / far planes through the mesh (a thin slab, each plane on a
            grid plane of vertices), parallel projection slab
  large     (label stress-large) big grids made in memory: 1.3 million and
            4.4 million tetrahedra, exact and classic against the reference
            at 64 x 64 (about 65 s and 2.7 GB here)

For every case and every method (exact with each ordering: automatic,
mpvo, order-independent, centroid; classic with automatic and
order-independent; the blend modes maximum, minimum and average where the
case has "blend"), the mapper renders two frames with CaptureVolumeImage and
one of:
  - image: its float image composited in float over the background, against
    vtkPTReferenceRenderer's float image (TestAccuracy.py's metrics): EXACT
    (automatic, mpvo, order-independent) and every blend mode within 1/255 at
    every pixel; CLASSIC and EXACT with the (approximate) centroid order
    print their error and must be finite and at least CLASSIC_MIN_PSNR (30
    dB, justified where it is defined), or the case's own bound where the
    README documents the weakness it meets (wide_170_inside: 20 dB);
  - error: exactly one ErrorEvent over the two frames (once per cause) that
    says the case's keyword, nothing drawn, and the reference refusing it
    too (Render() 0, one error) or drawing nothing;
  - blank: nothing drawn, no error, at most the warnings the case names.
Warnings: exactly one per named cause over two frames (e.g. "non-finite"),
none otherwise (an A-buffer overflow redrawn, as TestAccuracy.py does, is
not counted). The input must be unmodified: its points, cells and point
arrays equal a deep copy made before (NaN equal to NaN) and its MTime
unchanged. A crash or a hang fails the test (ctest's timeout); each case
prints its name before it runs.

Run with /usr/bin/python3 and PYTHONPATH = the build's site-packages, under a
display (Xvfb). Images of failing variants go to DIR/GROUP/. Exit status: 0
pass, 1 fail.
"""
import argparse
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Accuracy"))
import TestAccuracy as ta  # noqa: E402 (scenes, rendering, metrics)

# Not to be loosened: the exact method and the blend modes against the reference, in float.
EXACT_MAX_FLOAT_ERROR = 1.0 / 255.0
# Classic (and exact with the approximate centroid order) is not exact: its
# error is printed and bounded. README's accuracy table has classic at 37.9
# to 51.3 dB on every ordinary scene (no clipping plane through the mesh,
# no opaque-at-once unit distance, no 1/1000 layer); the generated meshes
# here are coarser (11 cells a side), which raises the error of its linear
# colour across each triangle. 30 dB (an RMSE of 0.032, 2.5x comb's) is
# well below every ordinary figure and far above a catastrophic image (a
# blank volume, an opaque sheet, a black polygon: under 20 dB on these
# scenes). Cases that hit a weakness the README documents set their own
# bound and say why.
CLASSIC_MIN_PSNR = 30.0

vtk = None
pt = None
M = None


def import_vtk():
    global vtk, pt, M
    ta.import_vtk()
    vtk, pt = ta.vtk, ta.pt
    M = pt.vtkPTVolumeMapper
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.numpy_support import numpy_to_vtkIdTypeArray
    from vtkmodules.util.vtkConstants import VTK_STRING
    from vtkmodules.vtkCommonCore import vtkCommand, vtkFloatArray, vtkPoints
    from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_TETRA, VTK_TRIANGLE,
                                               vtkCellArray, vtkImageData)
    for k, v in list(locals().items()):
        setattr(vtk, k, v)


# --- meshes --------------------------------------------------------------------

def blob(xyz):
    """The analytic scalar on [-0.5, 0.5]^3: two Gaussian lobes in [0, 1]."""
    a = np.exp(-np.sum((xyz - [0.12, 0.05, 0.0]) ** 2, axis=1) / 0.06)
    b = np.exp(-np.sum((xyz - [-0.22, -0.1, 0.1]) ** 2, axis=1) / 0.015)
    return np.clip(0.85 * a + 0.5 * b, 0.0, 1.0)


def grid_tets(n, lo=-0.5, hi=0.5):
    """vtkImageData n^3 points on [lo, hi]^3 tetrahedralized by vtkPTTetrahedralize
    (5 (n-1)^3 tetrahedra) with point scalars "s" = blob(...) of the unit-cube position."""
    image = vtk.vtkImageData()
    image.SetDimensions(n, n, n)
    h = (hi - lo) / (n - 1)
    image.SetSpacing(h, h, h)
    image.SetOrigin(lo, lo, lo)
    mesh = pt.scene.tetrahedra(image)
    xyz = vtk.vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    unit = (xyz - lo) / (hi - lo) - 0.5
    set_scalars(mesh, blob(unit))
    return mesh


def set_scalars(mesh, values, vtk_type=None):
    array = vtk.numpy_to_vtk(np.ascontiguousarray(values), deep=1, array_type=vtk_type)
    array.SetName("s")
    mesh.GetPointData().RemoveArray("s")
    mesh.GetPointData().SetScalars(array)


def arrays_of(mesh):
    """(points, tets, s) of a tetrahedral grid as float64 / int64 numpy arrays."""
    xyz = vtk.vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    ids = vtk.vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).astype(np.int64)
    s = vtk.vtk_to_numpy(mesh.GetPointData().GetArray("s")).astype(np.float64)
    return xyz, ids.reshape(-1, 4), s


def grid_of(points, tets, s, cell_type=None, sizes=None):
    """A vtkUnstructuredGrid of numpy points, connectivity (M x k or flat with `sizes`) and
    point scalars "s" (any length: ids and scalars are NOT checked here, on purpose)."""
    grid = vtk.vtkUnstructuredGrid()
    points_vtk = vtk.vtkPoints()
    points_vtk.SetData(vtk.numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=1))
    grid.SetPoints(points_vtk)
    tets = np.asarray(tets, dtype=np.int64)
    if sizes is None:
        k = tets.shape[1] if tets.ndim == 2 and len(tets) else 4
        sizes = np.full(len(tets), k, dtype=np.int64)
    sizes = np.asarray(sizes, dtype=np.int64)
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    cells = vtk.vtkCellArray()
    cells.SetData(vtk.numpy_to_vtkIdTypeArray(offsets, deep=1),
                  vtk.numpy_to_vtkIdTypeArray(np.ascontiguousarray(tets.ravel()), deep=1))
    if cell_type is None or np.isscalar(cell_type):
        grid.SetCells(vtk.VTK_TETRA if cell_type is None else cell_type, cells)
    else:
        types = vtk.numpy_to_vtk(np.asarray(cell_type, dtype=np.uint8), deep=1,
                                 array_type=3)  # VTK_UNSIGNED_CHAR
        grid.SetCells(types, cells)
    set_scalars(grid, np.asarray(s, dtype=np.float64))
    return grid


def default_property(lo=0.0, hi=1.0, unit_distance=0.25):
    at = lambda t: lo + t * (hi - lo)  # noqa: E731
    return ta.make_property(
        [(at(t), r, g, b) for t, r, g, b in ta.RAMP],
        [(at(0.0), 0.0), (at(0.08), 0.0), (at(0.2), 0.08), (at(0.5), 0.35), (at(1.0), 0.8)],
        unit_distance)


def scene_of(name, mesh, prop=None, size=None, convex=True):
    scene = ta.Scene(name, mesh, "s", prop or default_property(), [0.05, 0.05, 0.08],
                     size or SIZE, convex)
    scene.reset_camera(azimuth=35, elevation=25, zoom=1.1)
    scene.expect = "image"
    scene.error_keyword = None
    scene.warnings = []          # causes of exactly one warning each
    scene.classic_min_psnr = CLASSIC_MIN_PSNR
    scene.blend = False
    scene.why = ""
    return scene


SIZE = (96, 96)
N = 12  # grid points a side: 5 * 11^3 = 6655 tetrahedra


def base_scene(name):
    return scene_of(name, grid_tets(N))


def mapped_scene(name, offset, scale, vtk_type=None):
    """Scalars s' = offset + scale s and the transfer function's nodes mapped alike: the
    exact image is the unmapped one's."""
    mesh = grid_tets(N)
    _, _, s = arrays_of(mesh)
    set_scalars(mesh, offset + scale * s, vtk_type)
    return scene_of(name, mesh, default_property(offset, offset + scale))


def modified_scene(name, points=None, s=None, tets=None):
    xyz, ids, values = arrays_of(grid_tets(N))
    return scene_of(name, grid_of(xyz if points is None else points(xyz),
                                  ids if tets is None else tets(ids),
                                  values if s is None else s(values)))


def centre_point(xyz):
    return int(np.argmin(np.linalg.norm(xyz - [0.12, 0.05, 0.0], axis=1)))


def set_at(array, index, value):
    array = array.copy()
    array[index] = value
    return array


# --- cases: values ---------------------------------------------------------------

def values_cases():
    cases = []

    def nan_scalar():
        sc = modified_scene("nan_scalar", s=lambda s: set_at(s, 800, np.nan))
        sc.warnings = ["non-finite"]
        sc.blend = True
        return sc

    def scalar_at(name, value, index):
        def make():
            xyz, _, _ = arrays_of(grid_tets(N))
            p = centre_point(xyz) if index is None else index
            sc = modified_scene(name, s=lambda s: set_at(s, p, value))
            sc.warnings = ["non-finite"]
            return sc
        return make

    def coordinate_at(name, value, axis):
        def make():
            xyz, _, _ = arrays_of(grid_tets(N))
            p = centre_point(xyz)
            pts = xyz.copy()
            pts[p, axis] = value
            sc = modified_scene(name, points=lambda _: pts)
            sc.warnings = ["non-finite"]
            sc.blend = True
            return sc
        return make

    def all_nan():
        sc = modified_scene("all_nan", s=lambda s: np.full_like(s, np.nan))
        sc.expect = "blank"
        sc.warnings = ["non-finite"]
        return sc

    def translated(name, offset):
        # The mesh far from the origin, the camera framing it (scene_of) as it frames the
        # mesh at the origin: positions of 1e6 or 1e9 with cells of 1/11.
        def make():
            sc = modified_scene(name, points=lambda xyz: xyz + offset)
            sc.blend = True
            return sc
        return make

    def scaled(name, factor):
        def make():
            sc = modified_scene(name, points=lambda xyz: xyz * factor)
            sc.prop.SetScalarOpacityUnitDistance(0.25 * factor)
            sc.reset_camera(azimuth=35, elevation=25, zoom=1.1)
            return sc
        return make

    cases += [
        ("nan_scalar", nan_scalar),
        ("inf_scalar", scalar_at("inf_scalar", np.inf, None)),
        ("minus_inf_scalar", scalar_at("minus_inf_scalar", -np.inf, None)),
        ("nan_scalar_corner", scalar_at("nan_scalar_corner", np.nan, 0)),
        ("inf_coordinate", coordinate_at("inf_coordinate", np.inf, 1)),
        ("nan_coordinate", coordinate_at("nan_coordinate", np.nan, 0)),
        ("minus_inf_coordinate", coordinate_at("minus_inf_coordinate", -np.inf, 2)),
        ("all_nan", all_nan),
        ("offset_1e4", lambda: blend_on(mapped_scene("offset_1e4", 1.0e4, 1.0e-3))),
        ("offset_1e8", lambda: mapped_scene("offset_1e8", 1.0e8, 1.0e-2)),
        ("huge_1e300", lambda: blend_on(mapped_scene("huge_1e300", 0.0, 1.0e300))),
        ("huge_offset_1e300", lambda: mapped_scene("huge_offset_1e300", 1.0e300, 1.0e297)),
        ("tiny_1e-300", lambda: mapped_scene("tiny_1e-300", 0.0, 1.0e-300)),
        ("negative_huge", lambda: mapped_scene("negative_huge", -1.0e300, 1.0e299)),
        ("float32_near_max", lambda: mapped_scene("float32_near_max", 0.0, 3.0e38,
                                                  vtk_type=10)),  # VTK_FLOAT
        ("translated_1e6", translated("translated_1e6", np.array([1.0e6, -2.0e6, 0.5e6]))),
        ("translated_1e9", translated("translated_1e9", np.array([1.0e9, 0.0, 0.0]))),
        ("scaled_1e-6", scaled("scaled_1e-6", 1.0e-6)),
        ("scaled_1e6", scaled("scaled_1e6", 1.0e6)),
    ]
    return cases


def blend_on(scene):
    scene.blend = True
    return scene


# --- cases: ids --------------------------------------------------------------------

def ids_cases():
    def bad_id(name, value, keyword="point id"):
        def make():
            npoints = grid_tets(N).GetNumberOfPoints()
            v = npoints if value is None else value
            sc = modified_scene(name, tets=lambda ids: set_at(ids, (len(ids) // 2, 2), v))
            sc.expect = "error"
            sc.error_keyword = keyword
            return sc
        return make

    def short_scalars():
        sc = modified_scene("short_scalars", s=lambda s: s[: len(s) - 7])
        sc.expect = "error"
        sc.error_keyword = "values for"
        return sc

    def hexahedron_bad_id():
        # One hexahedron (split by the mapper's tetrahedralizer) with an id out of range.
        xyz, _, s = arrays_of(grid_tets(3))
        hexes = np.array([[0, 1, 4, 3, 9, 10, 13, 12], [4, 5, 8, 7, 13, 14, 17, 10 ** 6]])
        sc = scene_of("hexahedron_bad_id", grid_of(xyz, hexes, s, cell_type=vtk.VTK_HEXAHEDRON))
        sc.expect = "error"
        sc.error_keyword = "point ids out of range"
        return sc

    def wrong_size():
        # A "tetrahedron" with 3 point ids (a cell array that lies about its type).
        xyz, ids, s = arrays_of(grid_tets(N))
        flat = np.concatenate([ids[:10].ravel(), ids[10, :3], ids[11:].ravel()])
        sizes = np.full(len(ids), 4)
        sizes[10] = 3
        sc = scene_of("wrong_size", grid_of(xyz, flat, s, sizes=sizes))
        sc.expect = "error"
        sc.error_keyword = "4 point"
        return sc

    def no_cells():
        xyz, _, s = arrays_of(grid_tets(N))
        sc = scene_of("no_cells", grid_of(xyz, np.zeros((0, 4)), s))
        sc.expect = "blank"
        return sc

    return [
        ("id_out_of_range", bad_id("id_out_of_range", None)),  # None: the number of points
        ("id_negative", bad_id("id_negative", -1)),
        ("id_2_to_40", bad_id("id_2_to_40", 2 ** 40)),
        ("short_scalars", short_scalars),
        ("hexahedron_bad_id", hexahedron_bad_id),
        ("wrong_size", wrong_size),
        ("no_cells", no_cells),
    ]


# --- cases: degenerate cells ----------------------------------------------------------

def extra_cells_scene(name, make_cells, count=60, seed=1):
    """The base grid plus `count` extra cells from make_cells(rng, base point) (4 x 3 points
    each), with the blob's scalars at their points: visible, inside the volume."""
    rng = np.random.default_rng(seed)
    xyz, ids, s = arrays_of(grid_tets(N))
    extra_points, extra_ids = [], []
    for i in range(count):
        base = rng.uniform(-0.3, 0.3, 3)
        pts = make_cells(rng, base)
        extra_ids.append(len(xyz) + 4 * i + np.arange(4))
        extra_points.append(pts)
    extra_points = np.concatenate(extra_points)
    points = np.concatenate([xyz, extra_points])
    values = np.concatenate([s, 0.3 + 0.7 * blob(extra_points)])
    tets = np.concatenate([ids, np.array(extra_ids)])
    return scene_of(name, grid_of(points, tets, values))


def cells_cases():
    def coplanar(rng, base):
        # Four points in one plane: zero volume.
        u, v = rng.normal(size=3), rng.normal(size=3)
        return np.array([base, base + 0.1 * u, base + 0.1 * v, base + 0.05 * (u + v)])

    def needle(rng, base):
        # 0.3 long, 1e-5 across.
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        e = np.cross(d, [0.3, 0.5, 0.7])
        e /= np.linalg.norm(e)
        f = np.cross(d, e)
        return np.array([base, base + 1e-5 * e, base + 1e-5 * f, base + 0.3 * d])

    def cap(rng, base):
        # A triangle with its fourth vertex 1e-6 above the centroid: almost flat.
        a, b, c = base, base + [0.12, 0.0, 0.01], base + [0.03, 0.11, -0.02]
        n = np.cross(b - a, c - a)
        return np.array([a, b, c, (a + b + c) / 3 + 1e-6 * n / np.linalg.norm(n)])

    def sliver(rng, base):
        # A square's four corners, two of them lifted 1e-6: four good edges, no volume.
        h = 0.1
        return np.array([base, base + [h, 0, 1e-6], base + [h, h, 0], base + [0, h, 1e-6]])

    def repeated(rng, base):
        d = rng.normal(size=(2, 3)) * 0.1
        return np.array([base, base + d[0], base + d[1], base + d[0]])

    def repeated_id():
        xyz, ids, s = arrays_of(grid_tets(N))
        tets = ids.copy()
        tets[::7, 3] = tets[::7, 0]  # every 7th tetrahedron collapsed onto a repeated point id
        return scene_of("repeated_id", grid_of(xyz, tets, s))

    def zero_thickness():
        # Issue #12 item 12: a rectilinear grid with a repeated coordinate.
        xs = np.linspace(-0.5, 0.5, N)
        zs = np.concatenate([xs[:6], [xs[5]], xs[6:]])
        grid = vtk.vtkRectilinearGrid()
        grid.SetDimensions(len(xs), len(xs), len(zs))
        grid.SetXCoordinates(vtk.numpy_to_vtk(xs.copy(), deep=1))
        grid.SetYCoordinates(vtk.numpy_to_vtk(xs.copy(), deep=1))
        grid.SetZCoordinates(vtk.numpy_to_vtk(zs.copy(), deep=1))
        z, y, x = np.meshgrid(zs, xs, xs, indexing="ij")
        array = vtk.numpy_to_vtk(blob(np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)), deep=1)
        array.SetName("s")
        grid.GetPointData().SetScalars(array)
        sc = scene_of("zero_thickness", grid)  # the mapper tetrahedralizes it itself
        sc.reference_mesh = pt.scene.tetrahedra(grid)
        sc.blend = True
        return sc

    def mixed_2d():
        # Triangles among the tetrahedra: dropped with one warning.
        xyz, ids, s = arrays_of(grid_tets(N))
        flat = np.concatenate([ids.ravel(), ids[:20, :3].ravel()])
        sizes = np.concatenate([np.full(len(ids), 4), np.full(20, 3)])
        types = np.concatenate([np.full(len(ids), vtk.VTK_TETRA), np.full(20, vtk.VTK_TRIANGLE)])
        sc = scene_of("mixed_2d", grid_of(xyz, flat, s, cell_type=types, sizes=sizes))
        sc.reference_mesh = grid_of(xyz, ids, s)
        sc.warnings = ["dimension lower than 3"]
        return sc

    return [
        ("coplanar", lambda: blend_on(extra_cells_scene("coplanar", coplanar))),
        ("needles", lambda: blend_on(extra_cells_scene("needles", needle))),
        ("caps", lambda: extra_cells_scene("caps", cap)),
        ("slivers", lambda: extra_cells_scene("slivers", sliver)),
        ("repeated_point", lambda: extra_cells_scene("repeated_point", repeated)),
        ("repeated_id", repeated_id),
        ("zero_thickness", zero_thickness),
        ("mixed_2d", mixed_2d),
    ]


# --- cases: cameras -----------------------------------------------------------------

def look(scene, eye, focal, up=(0, 0, 1), angle=30.0, reset=True):
    cam = scene.camera
    cam.SetPosition(*eye)
    cam.SetFocalPoint(*focal)
    cam.SetViewUp(*up)
    cam.SetViewAngle(angle)
    cam.OrthogonalizeViewUp()
    if reset:
        scene.reset_clipping_range()
    return scene


def cameras_cases():
    h = 1.0 / (N - 1)

    def eye_on_vertex():
        # An interior vertex of the grid (a corner of 20 tetrahedra).
        sc = base_scene("eye_on_vertex")
        v = -0.5 + 3 * h
        return look(sc, (v, v, v), (0.2, 0.1, 0.0), angle=60.0)

    def eye_on_boundary_vertex():
        sc = base_scene("eye_on_boundary_vertex")
        return look(sc, (0.5, 0.5, 0.5), (0.0, 0.0, 0.0), angle=70.0)

    def eye_on_face_plane_outside():
        # Outside the cube, in the plane of its top face (z = 0.5) and of a row of cell faces.
        sc = base_scene("eye_on_face_plane_outside")
        return look(sc, (2.2, -1.4, 0.5), (0.0, 0.0, 0.5), angle=45.0)

    def eye_on_face_plane_inside():
        # Inside, on the grid plane x = -0.5 + 4h shared by many faces.
        sc = base_scene("eye_on_face_plane_inside")
        return look(sc, (-0.5 + 4 * h, -0.3, 0.05), (0.3, 0.4, 0.0), angle=60.0)

    def inside():
        sc = base_scene("inside")
        sc.blend = True
        return look(sc, (-0.1, -0.35, 0.07), (0.2, 0.2, 0.0), angle=75.0)

    def far(name, parallel):
        def make():
            sc = base_scene(name)
            cam = sc.camera
            focal = np.array(cam.GetFocalPoint())
            position = np.array(cam.GetPosition())
            distance = np.linalg.norm(position - focal)
            new_distance = 1.0e6
            if parallel:
                cam.ParallelProjectionOn()
                cam.SetParallelScale(distance * math.tan(math.radians(cam.GetViewAngle() / 2)))
            else:
                cam.SetViewAngle(math.degrees(2 * math.atan(
                    math.tan(math.radians(cam.GetViewAngle() / 2)) * distance / new_distance)))
            cam.SetPosition(*(focal + (position - focal) * new_distance / distance))
            sc.reset_clipping_range()
            sc.blend = True
            return sc
        return make

    def wide(name, angle):
        def make():
            sc = base_scene(name)
            d = np.array([0.6, -0.7, 0.45])
            d /= np.linalg.norm(d)
            # Just outside the bounding sphere (radius 0.87): the mesh fills the view.
            return look(sc, 0.95 * d, (0.0, 0.0, 0.0), angle=angle)
        return make

    def wide_inside():
        sc = base_scene("wide_170_inside")
        # The eye inside, 170 degrees: the cells around the eye, which reach
        # across the near plane, cover most of the image, and classic's
        # triangles lose what lies beyond it (README, methods table,
        # "clipping range"). Bounded as README's worst documented classic
        # weakness but one, the 1/1000 boundary layer (20.7 dB): 20 dB.
        sc.classic_min_psnr = 20.0
        sc.why = "classic's triangles clipped at the near plane around the eye"
        return look(sc, (0.05, -0.2, 0.1), (0.1, 0.3, 0.0), angle=170.0)

    return [
        ("eye_on_vertex", eye_on_vertex),
        ("eye_on_boundary_vertex", eye_on_boundary_vertex),
        ("eye_on_face_plane_outside", eye_on_face_plane_outside),
        ("eye_on_face_plane_inside", eye_on_face_plane_inside),
        ("inside", inside),
        ("far_1e6", far("far_1e6", False)),
        ("far_1e6_parallel", far("far_1e6_parallel", True)),
        ("wide_120", wide("wide_120", 120.0)),
        ("wide_150", wide("wide_150", 150.0)),
        ("wide_170_inside", wide_inside),
    ]


# --- cases: clipping -------------------------------------------------------------

def clipping_cases():
    h = 1.0 / (N - 1)

    def slab(name, near_offset, far_offset, parallel=False):
        def make():
            sc = base_scene(name)
            cam = sc.camera
            cam.SetPosition(0.0, -2.0, 0.0)
            cam.SetFocalPoint(0.0, 0.0, 0.0)
            cam.SetViewUp(0, 0, 1)
            if parallel:
                cam.ParallelProjectionOn()
                cam.SetParallelScale(0.6)
            else:
                cam.SetViewAngle(34.0)
            # The eye looks along +y at y = -2: the grid planes y = -0.5 + k h are at
            # distance 1.5 + k h.
            cam.SetClippingRange(2.0 + near_offset, 2.0 + far_offset)
            sc.blend = True
            return sc
        return make

    return [
        ("slab_thin", slab("slab_thin", -0.13, 0.11)),
        # Both planes on grid planes of vertices (y = -0.5 + 4h and -0.5 + 7h).
        ("slab_on_vertices", slab("slab_on_vertices", -0.5 + 4 * h, -0.5 + 7 * h)),
        ("near_through", slab("near_through", 0.02, 10.0)),
        ("far_through", slab("far_through", -1.0, -0.07)),
        ("slab_parallel", slab("slab_parallel", -0.2, 0.15, parallel=True)),
    ]


# --- cases: large -------------------------------------------------------------------

def large_cases():
    def big(name, n):
        def make():
            sc = scene_of(name, grid_tets(n), size=(64, 64))
            sc.big = True
            return sc
        return make

    return [
        ("grid_1.3M", big("grid_1.3M", 65)),     # 5 * 64^3 = 1,310,720 tetrahedra
        ("grid_4.4M", big("grid_4.4M", 97)),     # 5 * 96^3 = 4,423,680 tetrahedra
    ]


GROUPS = {"values": values_cases, "ids": ids_cases, "cells": cells_cases,
          "cameras": cameras_cases, "clipping": clipping_cases, "large": large_cases}


# --- running a case ------------------------------------------------------------------

def snapshot(mesh):
    """What the input holds, to tell later that nothing changed."""
    copy = vtk.vtkUnstructuredGrid() if mesh.IsA("vtkUnstructuredGrid") else mesh.NewInstance()
    copy.DeepCopy(mesh)
    return copy, mesh.GetMTime()


def same_data(a, b):
    def arrays(mesh):
        out = []
        if mesh.IsA("vtkPointSet") and mesh.GetPoints() is not None:
            out.append(vtk.vtk_to_numpy(mesh.GetPoints().GetData()))
        if mesh.IsA("vtkRectilinearGrid"):
            out += [vtk.vtk_to_numpy(c) for c in (mesh.GetXCoordinates(), mesh.GetYCoordinates(),
                                                   mesh.GetZCoordinates())]
        if mesh.IsA("vtkUnstructuredGrid") and mesh.GetCells() is not None:
            out.append(vtk.vtk_to_numpy(mesh.GetCells().GetConnectivityArray()))
            out.append(vtk.vtk_to_numpy(mesh.GetCells().GetOffsetsArray()))
            out.append(vtk.vtk_to_numpy(mesh.GetCellTypesArray()))
        pd = mesh.GetPointData()
        for i in range(pd.GetNumberOfArrays()):
            out.append(vtk.vtk_to_numpy(pd.GetArray(i)))
        return out
    xa, xb = arrays(a), arrays(b)
    return len(xa) == len(xb) and all(
        x.shape == y.shape and np.array_equal(x, y, equal_nan=x.dtype.kind == "f")
        for x, y in zip(xa, xb))


class Said:
    """ErrorEvent and WarningEvent messages of one object."""

    def __init__(self, obj):
        self.errors, self.warnings = [], []

        def observer(kind):
            @vtk.calldata_type(vtk.VTK_STRING)
            def on_event(caller, event, message):
                kind.append(str(message))
            return on_event

        obj.AddObserver(vtk.vtkCommand.ErrorEvent, observer(self.errors))
        obj.AddObserver(vtk.vtkCommand.WarningEvent, observer(self.warnings))


def render_mapper(scene, method, ordering=None, blend=None):
    """Two frames; (float RGBA or None, window RGB, mapper, Said)."""
    mapper = ta.pt_mapper(scene, method, ordering)
    if blend is not None:
        mapper.SetBlendMode(blend)
    mapper.CaptureVolumeImageOn()
    said = Said(mapper)
    renderer, window = ta.make_window(scene)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(scene.prop)
    renderer.AddVolume(volume)
    for _ in range(2):
        window.Render()
    for _ in range(3):  # the A-buffer grows from the last frame's count (TestAccuracy.py)
        if not mapper.GetLastFrameFellBack():
            break
        window.Render()
    rgb = pt.images.grab_rgb(window)
    image = mapper.GetLastVolumeImage()
    pixels = None
    if image is not None and image.GetPointData().GetScalars() is not None and \
            image.GetDimensions()[:2] == tuple(scene.size):
        pixels = pt.images.to_numpy(image).astype(np.float64)
    window.Finalize()
    said.warnings = [w for w in said.warnings if "A-buffer" not in w]
    return pixels, rgb, mapper, said


def render_reference(scene, blend=None):
    ref = pt.vtkPTReferenceRenderer()
    said = Said(ref)
    ref.SetInputData(getattr(scene, "reference_mesh", scene.mesh))
    ref.SetScalarArrayName(scene.array)
    ref.SetVolumeProperty(scene.prop)
    ref.SetCamera(scene.camera)
    ref.SetSize(*scene.size)
    ref.SetBackground(scene.background)
    if blend is not None:
        ref.SetBlendMode(blend)
        # The mapper's default range is vtkVolumeMapper's, [VTK_FLOAT_MIN, VTK_FLOAT_MAX]; the
        # reference's is the doubles'. Compared on the mapper's (scalars near 1e300 are out of it).
        ref.SetAverageIPScalarRange(*M().GetAverageIPScalarRange())
    ok = ref.Render() == 1
    rgba = pt.images.reference_rgba(ref).astype(np.float64) if ok else None
    return rgba, said, ref.GetLastRenderTime()


def variants(scene):
    E, C = M.EXACT, M.CLASSIC
    out = [("exact", E, None, None, "exact"),
           ("exact_mpvo", E, M.ORDERING_MPVO, None, "exact"),
           ("exact_oi", E, M.ORDERING_ORDER_INDEPENDENT, None, "exact"),
           ("exact_centroid", E, M.ORDERING_CENTROID, None, "approximate"),
           ("classic", C, None, None, "approximate"),
           ("classic_oi", C, M.ORDERING_ORDER_INDEPENDENT, None, "approximate")]
    if getattr(scene, "big", False):
        out = [out[0], out[4]]
    if scene.blend:
        out += [("exact_maximum", E, None, M.MAXIMUM_INTENSITY_BLEND, "exact"),
                ("classic_minimum", C, None, M.MINIMUM_INTENSITY_BLEND, "exact"),
                ("exact_average", E, None, M.AVERAGE_INTENSITY_BLEND, "exact")]
    return out


def run_case(scene, out_dir, failures):
    tag = scene.name
    cam = scene.camera
    print("case %s: %d cells, %d points, %s, view angle %g, clipping %s, expect %s%s"
          % (tag, scene.mesh.GetNumberOfCells(), scene.mesh.GetNumberOfPoints(),
             "parallel" if cam.GetParallelProjection() else "perspective", cam.GetViewAngle(),
             ["%.6g" % c for c in cam.GetClippingRange()], scene.expect,
             (" '%s'" % scene.error_keyword) if scene.error_keyword else ""), flush=True)

    def fail(what):
        failures.append("%s: %s" % (tag, what))
        print("  FAIL: " + what, flush=True)

    copy, mtime = snapshot(scene.mesh)
    references = {}

    def reference(blend):
        if blend not in references:
            references[blend] = render_reference(scene, blend)
        return references[blend]

    for name, method, ordering, blend, kind in variants(scene):
        start = time.perf_counter()
        pixels, rgb, mapper, said = render_mapper(scene, method, ordering, blend)
        seconds = time.perf_counter() - start
        background8 = pt.compare.to_8bit(np.asarray(scene.background))
        window_blank = bool(np.all(rgb == background8))
        volume_blank = pixels is None or float(np.abs(pixels).max()) == 0.0
        counts = "%d error(s), %d warning(s)" % (len(said.errors), len(said.warnings))
        if scene.expect == "error":
            ok = len(said.errors) == 1 and scene.error_keyword in said.errors[0] and \
                not said.warnings and window_blank and volume_blank
            print("  %-16s %s%s [%.2f s]" % (name, counts, (": " + said.errors[0][:140])
                                             if said.errors else "", seconds))
            if not ok:
                fail("%s: expected one error saying '%s' and nothing drawn; got %s %s, "
                     "window %s" % (name, scene.error_keyword, counts, said.errors[:2],
                                    "blank" if window_blank else "drawn"))
            continue
        if said.errors:
            fail("%s: unexpected error(s): %s" % (name, said.errors[:2]))
        expected_warnings = scene.warnings
        got = said.warnings
        if len(got) != len(expected_warnings) or not all(
                any(w in g for g in got) for w in expected_warnings):
            fail("%s: warnings %s, expected one each of %s" % (name, got[:3], expected_warnings))
        if scene.expect == "blank":
            print("  %-16s %s, %s [%.2f s]" % (name, counts,
                                               "blank" if window_blank else "DRAWN", seconds))
            if not (window_blank and volume_blank):
                fail("%s: something was drawn" % name)
            continue
        ref_rgba, ref_said, ref_seconds = reference(blend)
        if ref_rgba is None:
            fail("%s: the reference failed: %s" % (name, ref_said.errors[:2]))
            continue
        if pixels is None:
            fail("%s: no float image of the volume" % name)
            continue
        if not np.all(np.isfinite(pixels)):
            fail("%s: %d non-finite pixels" % (name, int(np.sum(~np.isfinite(pixels)))))
            pixels = np.nan_to_num(pixels, nan=1.0, posinf=1.0, neginf=1.0)
        under = np.broadcast_to(np.asarray(scene.background, dtype=np.float64),
                                ref_rgba[..., :3].shape)
        m = ta.metrics(pt.compare.composite(pixels, under), ref_rgba[..., :3])
        shown = float(np.mean(ref_rgba[..., 3] > 2.0 / 255.0))
        line = ("  %-16s float: PSNR %7.2f dB  max %.3e (%6.2f/255) at %s; %s; "
                "ordering %s; %.2f s (reference %.2f s, volume in %.0f%% of it)"
                % (name, m["psnr"], m["max"], 255 * m["max"], tuple(m["worst"]), counts,
                   M.GetOrderingName(mapper.GetLastOrderingUsed()), seconds, ref_seconds,
                   100 * shown))
        print(line, flush=True)
        if not (math.isfinite(m["max"]) and math.isfinite(m["rmse"])):
            fail("%s: metrics not finite" % name)
            continue
        bad = False
        if kind == "exact" and not m["max"] <= EXACT_MAX_FLOAT_ERROR:
            bad = True
            fail("%s: largest float error %.2f/255 > %g/255"
                 % (name, 255 * m["max"], 255 * EXACT_MAX_FLOAT_ERROR))
        if kind == "approximate" and not m["psnr"] >= scene.classic_min_psnr:
            bad = True
            fail("%s: PSNR %.2f dB < %g dB%s" % (name, m["psnr"], scene.classic_min_psnr,
                                                 (" (" + scene.why + ")") if scene.why else ""))
        if bad:
            os.makedirs(out_dir, exist_ok=True)
            pt.images.write_png(os.path.join(out_dir, "%s_%s_reference.png" % (tag, name)),
                                pt.compare.to_8bit(ref_rgba[..., :3]))
            pt.images.write_png(os.path.join(out_dir, "%s_%s.png" % (tag, name)),
                                pt.compare.to_8bit(pt.compare.composite(pixels, under)))
    if scene.expect == "error":
        ref_rgba, ref_said, _ = reference(None)
        ref_ok = (ref_rgba is None and len(ref_said.errors) == 1) or \
            (ref_rgba is not None and float(ref_rgba[..., 3].max()) == 0.0)
        print("  reference        %s, %d error(s)%s" % ("refused" if ref_rgba is None else
                                                      "rendered", len(ref_said.errors),
                                                      (": " + ref_said.errors[0][:140])
                                                      if ref_said.errors else ""))
        if not ref_ok:
            fail("reference: expected one error (or nothing drawn), got %s"
                 % (ref_said.errors[:2],))
    if scene.mesh.GetMTime() != mtime or not same_data(scene.mesh, copy):
        fail("the input was modified (MTime %d -> %d)" % (mtime, scene.mesh.GetMTime()))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output-dir", required=True)
    parser.add_argument("--size", type=int, nargs=2)
    parser.add_argument("--list", action="store_true")
    parser.add_argument("group", choices=sorted(GROUPS))
    parser.add_argument("cases", nargs="*")
    args = parser.parse_args()
    import_vtk()
    global SIZE
    if args.size:
        SIZE = tuple(args.size)
    cases = GROUPS[args.group]()
    if args.list:
        print("\n".join(name for name, _ in cases))
        return 0
    unknown = set(args.cases) - {name for name, _ in cases}
    if unknown:
        print("FAIL: no such case(s) in %s: %s" % (args.group, sorted(unknown)))
        return 1
    out_dir = os.path.join(args.output_dir, args.group)
    failures = []
    start = time.perf_counter()
    for name, make in cases:
        if args.cases and name not in args.cases:
            continue
        run_case(make(), out_dir, failures)
    print("TestStress %s: %d failure(s) in %.1f s" % (args.group, len(failures),
                                                     time.perf_counter() - start))
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
