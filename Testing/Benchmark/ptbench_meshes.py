"""ptbench: the non-convex meshes the benchmark makes itself from ../shared/data (never
committed; cached as .vtu in --cache-dir by ptbench_scenes), one recipe each:

  * threshold: a point array of a grid or mesh, tetrahedralized by vtkPTTetrahedralize
    (5 tetrahedra per hexahedron, the paper's checkerboard), then vtkThreshold on cells
    (a cell is kept when all four of its vertices lie in the range): for isabel_02.vti's
    velocityMag, the hurricane's fast winds, a ring around the eye with separate parts
    beside it.
  * subdivide: every tetrahedron of a TetGen / fTetWild mesh split 1-to-8 at its edge
    midpoints (4 corner tetrahedra and the inner octahedron cut along its shortest
    diagonal, as vtkPTTetrahedralize splits a quadratic tetrahedron), the point scalar
    interpolated linearly at the midpoints. Every face becomes the 4 triangles fixed by its
    edge midpoints, so the result is conforming, has the same boundary (non-convex where the
    original is) and the same piecewise-linear field on the coarse mesh's edges; 8x the
    cells, about 8x the work for every method.

Also: the convexity of a mesh as vtkPTMPVOSort sees it (GetMeshIsConvex, components,
reflex boundary edges), to check that a recipe gives what it says.
"""
import numpy as np


# Edges of a tetrahedron (v0..v3) in the order the midpoint ids are stored: m01 m02 m03 m12
# m13 m23 -> columns 4..9 of the 10-node table below.
EDGES = np.array([(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)])
# Corner children on the 10 nodes (v0 v1 v2 v3 m01 m02 m03 m12 m13 m23).
CORNERS = np.array([(0, 4, 5, 6), (4, 1, 7, 8), (5, 7, 2, 9), (6, 8, 9, 3)])
# The inner octahedron (m01 m02 m03 m12 m13 m23) cut along one of its three diagonals
# (pairs of opposite midpoints); the four tetrahedra around it, for each choice.
DIAGONALS = [(4, 9), (5, 8), (6, 7)]
INNER = {
    (4, 9): np.array([(4, 9, 5, 6), (4, 9, 6, 8), (4, 9, 8, 7), (4, 9, 7, 5)]),
    (5, 8): np.array([(5, 8, 4, 6), (5, 8, 6, 9), (5, 8, 9, 7), (5, 8, 7, 4)]),
    (6, 7): np.array([(6, 7, 4, 5), (6, 7, 5, 9), (6, 7, 9, 8), (6, 7, 8, 4)]),
}


def signed_volumes(pts, tets):
    a, b, c, d = (pts[tets[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6.0


def subdivide_arrays(pts, tets, scalar):
    """1-to-8 midpoint subdivision: (points, tetrahedra, point scalar) of the refined mesh.

    pts (P, 3), tets (N, 4) point ids, scalar (P,). The midpoint of every edge is one new
    point, shared by the cells around the edge (edges found with np.unique on the sorted
    id pairs), carrying the mean of the edge's two scalars. Each child keeps its parent's
    orientation (two ids swapped where its signed volume has the other sign).
    """
    pts = np.asarray(pts, dtype=np.float64)
    tets = np.asarray(tets, dtype=np.int64)
    scalar = np.asarray(scalar, dtype=np.float64)
    n, p = len(tets), len(pts)
    pairs = np.sort(tets[:, EDGES], axis=2).reshape(-1, 2)  # (6N, 2)
    edges, inverse = np.unique(pairs, axis=0, return_inverse=True)
    inverse = inverse.reshape(n, 6)
    mid_pts = 0.5 * (pts[edges[:, 0]] + pts[edges[:, 1]])
    mid_s = 0.5 * (scalar[edges[:, 0]] + scalar[edges[:, 1]])
    nodes = np.concatenate([tets, p + inverse], axis=1)  # (N, 10)
    all_pts = np.concatenate([pts, mid_pts])
    all_s = np.concatenate([scalar, mid_s])
    # Shortest diagonal of the inner octahedron, per cell.
    lengths = np.stack([np.linalg.norm(all_pts[nodes[:, i]] - all_pts[nodes[:, j]], axis=1)
                        for i, j in DIAGONALS], axis=1)
    choice = np.argmin(lengths, axis=1)
    children = np.empty((n, 8, 4), dtype=np.int64)
    rows = np.arange(n)[:, None, None]
    children[:, :4] = nodes[rows, CORNERS[None]]
    for k, diag in enumerate(DIAGONALS):
        sel = choice == k
        children[sel, 4:] = nodes[np.nonzero(sel)[0][:, None, None], INNER[diag][None]]
    parent_sign = np.sign(signed_volumes(pts, tets))
    children = children.reshape(-1, 4)
    flip = np.sign(signed_volumes(all_pts, children)) != np.repeat(parent_sign, 8)
    children[flip, 2], children[flip, 3] = children[flip, 3].copy(), children[flip, 2].copy()
    return all_pts, children, all_s


def grid_from_arrays(pts, tets, scalar, name="scalar"):
    """A vtkUnstructuredGrid of tetrahedra with one float point array, active."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkUnstructuredGrid
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(pts, dtype=np.float64), deep=True))
    n = len(tets)
    cells = vtkCellArray()
    offsets = numpy_to_vtkIdTypeArray(np.arange(0, 4 * n + 1, 4, dtype=np.int64), deep=True)
    conn = numpy_to_vtkIdTypeArray(np.ascontiguousarray(tets, dtype=np.int64).ravel(), deep=True)
    cells.SetData(offsets, conn)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)
    grid.SetCells(VTK_TETRA, cells)
    arr = numpy_to_vtk(np.ascontiguousarray(scalar, dtype=np.float32), deep=True)
    arr.SetName(name)
    grid.GetPointData().SetScalars(arr)
    return grid


def mesh_arrays(grid, array):
    """(points, tetrahedra, the point array's first component) of a tetrahedral grid."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    pts = vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).astype(np.int64)
    src = grid.GetPointData().GetArray(array) if array else grid.GetPointData().GetScalars()
    if src is None:
        raise RuntimeError("no point array '%s'" % array)
    s = vtk_to_numpy(src)
    s = s[:, 0] if s.ndim > 1 else s
    return pts, conn.reshape(-1, 4), s


def subdivided(tets_grid, array, levels=1):
    """tets_grid (tetrahedra only) split 1-to-8 `levels` times; one point array 'scalar'."""
    pts, tets, s = mesh_arrays(tets_grid, array)
    for _ in range(levels):
        pts, tets, s = subdivide_arrays(pts, tets, s)
    return grid_from_arrays(pts, tets, s)


def thresholded(tets_grid, array, lo, hi):
    """vtkThreshold of the tetrahedra on a point array: cells whose four vertices all lie in
    [lo, hi]; unused points dropped; one point array 'scalar'."""
    from vtkmodules.vtkCommonDataModel import vtkDataObject
    from vtkmodules.vtkFiltersCore import vtkThreshold
    th = vtkThreshold()
    th.SetInputData(tets_grid)
    th.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, array)
    th.SetLowerThreshold(lo)
    th.SetUpperThreshold(hi)
    th.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
    th.AllScalarsOn()
    th.Update()
    pts, tets, s = mesh_arrays(th.GetOutput(), array)
    used = np.unique(tets)  # vtkThreshold keeps only used points already; made sure here
    remap = np.full(len(pts), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return grid_from_arrays(pts[used], remap[tets], s[used])


def convexity(mesh):
    """How vtkPTMPVOSort sees the mesh: dict(convex, components, reflex_edges,
    boundary_faces, adjacency_s) (the adjacency is built by one traversal)."""
    import projectedtetra as pt
    from vtkmodules.vtkCommonMath import vtkMatrix4x4
    from vtkmodules.vtkRenderingCore import vtkCamera
    sort = pt.vtkPTMPVOSort()
    sort.SetInput(mesh)
    cam = vtkCamera()
    b = mesh.GetBounds()
    c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    cam.SetFocalPoint(*c)
    cam.SetPosition(c[0], c[1], c[2] + 10 * max(b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-9))
    sort.SetCamera(cam)
    sort.SetModelTransform(vtkMatrix4x4())
    sort.InitTraversal()
    return dict(convex=bool(sort.GetMeshIsConvex()), components=int(sort.GetNumberOfComponents()),
                reflex_edges=int(sort.GetNumberOfReflexEdges()),
                boundary_faces=int(sort.GetNumberOfBoundaryFaces()),
                adjacency_s=float(sort.GetLastAdjacencyBuildTime()))
