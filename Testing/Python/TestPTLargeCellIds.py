#!/usr/bin/env python3
"""Cell ids past 2^23 in the exact method (a mesh of 8,460,288 tetrahedra).

The exact method's vertices carry their cell's id to the fragment shader,
which reads that cell's planes and scalars. As a float attribute rounded
with int(id + 0.5), every odd id from 2^23 up read its neighbour's: a
plausible, wrong image. Here the built-in scene's 71,680 tetrahedra get the
ids 2^23 and up: 2^23 filler tetrahedra come first, all on one small
tetrahedron far outside the view (culled by the mapper, not drawn; skipped
by the reference's binning), so the test costs little more than the
built-in scene. The exact image must match the CPU reference as on the
built-in scene (PSNR >= 50 dB, largest error < 2/255 on the 8-bit images;
measured 86.0 dB and 1/255 at 128x128; before the fix 30.4 dB and 68/255).
About 20 s and 5.3 GB here.

Run with /usr/bin/python3 (PYTHONPATH = the build's site-packages) under a
display. Exit status 0 pass, 1 fail.
"""
import sys

import numpy as np
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkUnstructuredGrid
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkVolume, vtkVolumeProperty

import projectedtetra as pt
from projectedtetra.compare import Difference, to_8bit
from projectedtetra.images import grab_rgb, reference_rgba

FILLER = 1 << 23
SIZE = (128, 128)


def mesh_with_high_ids():
    star = pt.vtkPTBuiltInScene.NewMesh()
    from vtkmodules.util.numpy_support import vtk_to_numpy
    points = vtk_to_numpy(star.GetPoints().GetData()).astype(np.float64)
    density = vtk_to_numpy(star.GetPointData().GetArray("density")).astype(np.float64)
    conn = vtk_to_numpy(star.GetCells().GetConnectivityArray()).astype(np.int64)
    lo = points.min(axis=0)
    hi = points.max(axis=0)
    # One small tetrahedron far off to the side (outside any view of the star), density 0.
    far = lo - 50.0 * (hi - lo)
    filler_points = far + 0.01 * np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    n = len(points)
    all_points = np.vstack([points, filler_points])
    all_density = np.concatenate([density, np.zeros(4)])
    filler_conn = np.tile(np.arange(n, n + 4, dtype=np.int64), FILLER)
    connectivity = np.concatenate([filler_conn, conn])
    ncells = FILLER + star.GetNumberOfCells()
    offsets = np.arange(0, 4 * ncells + 1, 4, dtype=np.int64)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=1),
                  numpy_to_vtkIdTypeArray(connectivity, deep=1))
    grid = vtkUnstructuredGrid()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(all_points, deep=1))
    grid.SetPoints(vtk_points)
    grid.SetCells(VTK_TETRA, cells)
    array = numpy_to_vtk(all_density, deep=1)
    array.SetName("density")
    grid.GetPointData().SetScalars(array)
    return star, grid


def main():
    star, grid = mesh_with_high_ids()
    print("mesh: %d tetrahedra, the built-in scene's %d with ids %d to %d"
          % (grid.GetNumberOfCells(), star.GetNumberOfCells(), FILLER, grid.GetNumberOfCells() - 1))
    prop = vtkVolumeProperty()
    pt.vtkPTBuiltInScene.ConfigureProperty(prop)
    background = [0.0, 0.0, 0.0]
    pt.vtkPTBuiltInScene.GetBackground(background)

    mapper = pt.vtkPTVolumeMapper()
    mapper.SetInputData(grid)
    mapper.SetMethodToExact()
    # The filler shares one tetrahedron's faces, which MPVO would warn about:
    # the centroid order is exact enough for the star (as the accuracy tests show).
    mapper.SetOrdering(pt.vtkPTVolumeMapper.ORDERING_CENTROID)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.SetBackground(background)
    renderer.AddVolume(volume)
    camera = renderer.GetActiveCamera()
    pt.vtkPTBuiltInScene.ConfigureCamera(camera, star.GetBounds())
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*SIZE)
    window.AddRenderer(renderer)
    window.Render()
    image = grab_rgb(window)
    print("exact: %d tetrahedra, %d outside the view, %.2f s"
          % (mapper.GetNumberOfTetrahedra(), mapper.GetNumberOfCellsOutsideView(),
             mapper.GetLastRenderTime()))

    ref = pt.vtkPTReferenceRenderer()
    ref.SetInputData(grid)
    ref.SetScalarArrayName("density")
    ref.SetVolumeProperty(prop)
    ref.SetCamera(camera)
    ref.SetSize(*SIZE)
    ref.SetBackground(background)
    if ref.Render() != 1:
        print("FAIL: the reference renderer failed")
        return 1
    reference = to_8bit(reference_rgba(ref)[..., :3])
    print("reference: %.2f s" % ref.GetLastRenderTime())
    d = Difference(image, reference)
    print("exact against the reference: PSNR %.2f dB, largest %.0f/255" % (d.psnr, 255 * d.max))
    window.Finalize()
    lit = float((reference > 4).any(axis=2).mean())
    ok = mapper.GetNumberOfTetrahedra() == grid.GetNumberOfCells() and lit > 0.1
    ok = ok and d.psnr >= 50.0 and d.max < 2.0 / 255.0
    print("PASS" if ok else "FAIL: the exact image differs from the reference (or nothing drew)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
