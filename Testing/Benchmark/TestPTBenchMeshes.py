#!/usr/bin/python3
"""BenchmarkMeshes: the recipes of ptbench_meshes (the non-convex meshes the benchmark makes
from ../shared/data) on small generated meshes, so that it needs no data:

  * 1-to-8 midpoint subdivision of a binary star grid (vtkPTBinaryStarSource ->
    vtkPTTetrahedralize): 8x the cells, the same total volume, every child with its parent's
    orientation and a positive volume, 4x the boundary faces and no face shared by three
    cells (conforming), the scalar at each midpoint the mean of its edge's ends, and the
    vertices' scalars kept; vtkPTMPVOSort's convexity unchanged (the box stays convex).
  * the threshold recipe: exactly the cells whose four vertices all lie in the range, no
    unused point, the scalars carried over; a range that cuts the star's two bodies apart
    gives a mesh vtkPTMPVOSort finds not convex, with more than one component.

Exits non-zero with a message on the first failed check.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import ptbench_meshes as pm  # noqa: E402


def check(ok, what):
    if not ok:
        print("FAILED: " + what)
        sys.exit(1)
    print("ok: " + what)


def boundary(tets):
    faces = np.sort(tets[:, [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]].reshape(-1, 3), axis=1)
    _, counts = np.unique(faces, axis=0, return_counts=True)
    return int((counts == 1).sum()), int((counts > 2).sum())


def main():
    import projectedtetra as pt
    from projectedtetra.scene import tetrahedra
    src = pt.vtkPTBinaryStarSource()
    src.SetDimensions(9, 9, 5)
    src.Update()
    star = tetrahedra(src.GetOutput())
    pts, tets, s = pm.mesh_arrays(star, "density")
    n = len(tets)

    # Subdivision.
    grid = pm.subdivided(star, "density", 1)
    p2, t2, s2 = pm.mesh_arrays(grid, "scalar")
    check(len(t2) == 8 * n, "8 children per tetrahedron (%d -> %d)" % (n, len(t2)))
    v1, v2 = pm.signed_volumes(pts, tets), pm.signed_volumes(p2, t2)
    check(abs(np.abs(v2).sum() - np.abs(v1).sum()) <= 1e-9 * np.abs(v1).sum(),
          "total volume kept (%.9g, %.9g)" % (np.abs(v1).sum(), np.abs(v2).sum()))
    check(np.all(np.sign(v2) == np.repeat(np.sign(v1), 8)) and np.all(np.abs(v2) > 0),
          "every child has its parent's orientation and a non-zero volume")
    b1, nm1 = boundary(tets)
    b2, nm2 = boundary(t2)
    check(b2 == 4 * b1 and nm2 == 0, "conforming: boundary faces %d -> %d, %d non-manifold"
          % (b1, b2, nm2))
    check(np.allclose(p2[:len(pts)], pts) and np.allclose(s2[:len(pts)], s, atol=1e-6),
          "the original points and their scalars come first, unchanged")
    # Each new point is the midpoint of an edge of the original mesh, its scalar the mean.
    pairs = np.unique(np.sort(tets[:, pm.EDGES], axis=2).reshape(-1, 2), axis=0)
    check(len(p2) == len(pts) + len(pairs), "one new point per edge (%d edges)" % len(pairs))
    mid = 0.5 * (pts[pairs[:, 0]] + pts[pairs[:, 1]])
    mid_s = 0.5 * (s[pairs[:, 0]] + s[pairs[:, 1]])
    check(np.allclose(p2[len(pts):], mid) and np.allclose(s2[len(pts):], mid_s, atol=1e-6),
          "new points at the edge midpoints with the mean scalar (linear interpolation)")
    c1, c2 = pm.convexity(star), pm.convexity(grid)
    check(c1["convex"] and c2["convex"] and c2["components"] == 1,
          "the star's box is convex before and after (vtkPTMPVOSort)")

    # Threshold.
    lo = float(np.percentile(s, 90))  # the two stars' cores, apart
    th = pm.thresholded(star, "density", lo, 1e30)
    p3, t3, s3 = pm.mesh_arrays(th, "scalar")
    keep = s[tets].min(axis=1) >= lo
    check(len(t3) == int(keep.sum()) and len(t3) > 0,
          "threshold keeps the %d cells with all 4 vertices >= %.3g" % (keep.sum(), lo))
    check(len(np.unique(t3)) == len(p3), "no unused point")
    check(np.all(s3 >= lo - 1e-6), "every kept point's scalar in the range")
    got = np.sort(np.sort(p3[t3].reshape(len(t3), -1), axis=1), axis=0)
    want = np.sort(np.sort(pts[tets[keep]].reshape(int(keep.sum()), -1), axis=1), axis=0)
    check(np.allclose(got, want), "the kept cells are those cells (same vertex positions)")
    c3 = pm.convexity(th)
    check(not c3["convex"] and c3["components"] >= 2,
          "the two stars' cores: not convex, %d components, %d reflex edges"
          % (c3["components"], c3["reflex_edges"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
