#!/usr/bin/env python3
"""The exact method on meshes past what its old encodings held.

usage: TestPTLargeMeshes.py [--beyond-texture-limit]

Cell ids past 2^23 (a mesh of 8,460,288 tetrahedra):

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

--beyond-texture-limit: 22.4 million filler tetrahedra, past one texture
buffer's limit for the exact method's 6 texels a cell (2^27 texels on
llvmpipe: 22,369,621 cells), the built-in scene's cells in the second
buffer. Creating one such buffer crashed the driver (SIGSEGV, no error);
then the mapper refused the mesh; now its cells are split over up to four
buffers and the image must match the reference as above.

Run with /usr/bin/python3 (PYTHONPATH = the build's site-packages) under a
display. Exit status 0 pass, 1 fail.
"""
import sys

import numpy as np
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkUnstructuredGrid
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkVolume, vtkVolumeProperty

import projectedtetra as pt
from projectedtetra.compare import Difference, to_8bit
from projectedtetra.images import grab_rgb, reference_rgba

SIZE = (128, 128)


def mesh_with_high_ids(filler):
    star = pt.vtkPTBuiltInScene.NewMesh()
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
    connectivity = np.concatenate([np.tile(np.arange(n, n + 4, dtype=np.int64), filler), conn])
    ncells = filler + star.GetNumberOfCells()
    offsets = np.arange(0, 4 * ncells + 1, 4, dtype=np.int64)
    cells = vtkCellArray()
    # Shallow: the VTK arrays use numpy's memory (kept alive with the grid).
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=0),
                  numpy_to_vtkIdTypeArray(connectivity, deep=0))
    grid = vtkUnstructuredGrid()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(all_points, deep=1))
    grid.SetPoints(vtk_points)
    grid.SetCells(VTK_TETRA, cells)
    array = numpy_to_vtk(all_density, deep=1)
    array.SetName("density")
    grid.GetPointData().SetScalars(array)
    grid.keep_alive = (offsets, connectivity)
    return star, grid


def render(grid, star, method, frames=1):
    """(mapper, RGB uint8 image of the first frame, camera, property, background, ErrorEvent
    messages over `frames` frames)."""
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_STRING
    from vtkmodules.vtkCommonCore import vtkCommand

    prop = vtkVolumeProperty()
    pt.vtkPTBuiltInScene.ConfigureProperty(prop)
    background = [0.0, 0.0, 0.0]
    pt.vtkPTBuiltInScene.GetBackground(background)
    mapper = pt.vtkPTVolumeMapper()
    mapper.SetInputData(grid)
    mapper.SetMethod(method)
    # The filler shares one tetrahedron's faces, which MPVO would warn about:
    # the centroid order is exact enough for the star (as the accuracy tests show).
    mapper.SetOrdering(pt.vtkPTVolumeMapper.ORDERING_CENTROID)
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, message):
        errors.append(message)

    mapper.AddObserver(vtkCommand.ErrorEvent, on_error)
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
    for _ in range(frames - 1):
        window.Render()
    window.Finalize()
    return mapper, image, camera, prop, background, errors


def against_reference(filler, label):
    """The built-in scene after `filler` culled tetrahedra, exact method against the reference."""
    star, grid = mesh_with_high_ids(filler)
    print("mesh: %d tetrahedra, the built-in scene's %d with ids %d to %d"
          % (grid.GetNumberOfCells(), star.GetNumberOfCells(), filler,
             grid.GetNumberOfCells() - 1))
    # Two frames: a problem would be said once for the mesh, not once a frame.
    mapper, image, camera, prop, background, errors = render(
        grid, star, pt.vtkPTVolumeMapper.EXACT, frames=2)
    print("exact: %d tetrahedra, %.2f s, %d error(s)%s"
          % (mapper.GetNumberOfTetrahedra(), mapper.GetLastRenderTime(), len(errors),
             (": " + str(errors[0])) if errors else ""))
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
    lit = float((reference > 4).any(axis=2).mean())
    ok = (not errors and mapper.GetNumberOfTetrahedra() == grid.GetNumberOfCells() and lit > 0.1
          and d.psnr >= 50.0 and d.max < 2.0 / 255.0)
    print("PASS" if ok else "FAIL: %s: the exact image differs from the reference (or nothing "
          "drew)" % label)
    return 0 if ok else 1


def high_ids():
    return against_reference(1 << 23, "cell ids past 2^23")


def beyond_texture_limit():
    return against_reference(22400000 - 71680, "past one texture buffer")


def main():
    if "--beyond-texture-limit" in sys.argv[1:]:
        return beyond_texture_limit()
    return high_ids()


if __name__ == "__main__":
    sys.exit(main())
