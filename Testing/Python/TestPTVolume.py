"""The projectedtetra Python package in a plain VTK pipeline.

vtkPTBinaryStarSource -> vtkPTTetrahedralize -> vtkPTVolumeMapper in an
offscreen vtkRenderWindow, with the built-in scene's transfer function and
camera (vtkPTBuiltInScene). Checks the mapper's counters, that the first
frame is not just background, and compares that frame with a baseline
through vtkTesting (threshold explicit, --threshold). Then the float image
of the volume (CaptureVolumeImage, GetLastVolumeImage) for both methods and
every ordering: its composite over the background is what the 8-bit window
shows, to the window's rounding.

usage: TestPTVolume.py --baseline PythonPTVolume.png --output-dir DIR [--name NAME]
                       [--threshold T]

Runs under /usr/bin/python3 (PYTHONPATH = the build's lib/python3/site-packages)
and under pvpython. Without a baseline it writes the frame to
DIR/NAME/PythonPTVolume.png and fails, saying so.
"""
import argparse
import os
import sys

WIDTH, HEIGHT = 400, 300
# vtkTesting's image error (vtkImageDifference, averaged over the image, the
# smallest over small shifts); 0.15 is what vtkRegressionTestImage uses.
DEFAULT_THRESHOLD = 0.15


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", required=True)
    parser.add_argument("--output-dir", required=True)
    parser.add_argument("--name", default="PythonPTVolume")
    parser.add_argument("--threshold", type=float, default=DEFAULT_THRESHOLD)
    args = parser.parse_args()
    out_dir = os.path.join(args.output_dir, args.name)
    os.makedirs(out_dir, exist_ok=True)

    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkFloatArray
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL factory overrides)
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import (vtkRenderWindow, vtkRenderer, vtkVolume,
                                             vtkVolumeProperty, vtkWindowToImageFilter)
    from vtkmodules.vtkTestingRendering import vtkTesting

    try:
        import projectedtetra as pt
    except ImportError as e:
        fail("cannot import projectedtetra (%s); PYTHONPATH=%s"
             % (e, os.environ.get("PYTHONPATH", "")))
    print("projectedtetra from " + os.path.dirname(pt.__file__))

    source = pt.vtkPTBinaryStarSource()
    tetrahedralize = pt.vtkPTTetrahedralize()
    tetrahedralize.SetInputConnection(source.GetOutputPort())
    mapper = pt.vtkPTVolumeMapper()
    mapper.SetInputConnection(tetrahedralize.GetOutputPort())
    tetrahedralize.Update()
    mesh = tetrahedralize.GetOutput()
    print("mesh: %d points, %d cells" % (mesh.GetNumberOfPoints(), mesh.GetNumberOfCells()))

    volume_property = vtkVolumeProperty()
    pt.vtkPTBuiltInScene.ConfigureProperty(volume_property)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(volume_property)

    renderer = vtkRenderer()
    background = [0.0, 0.0, 0.0]
    pt.vtkPTBuiltInScene.GetBackground(background)
    renderer.SetBackground(background)
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(WIDTH, HEIGHT)
    window.AddRenderer(renderer)
    pt.vtkPTBuiltInScene.ConfigureCamera(renderer.GetActiveCamera(), mesh.GetBounds())

    window.Render()

    tets = mapper.GetNumberOfTetrahedra()
    triangles = mapper.GetNumberOfTrianglesDrawn()
    print("mapper: %d tetrahedra, %d triangles; sort %.4f s, classify+decompose %.4f s, "
          "draw %.4f s, total %.4f s" % (tets, triangles, mapper.GetLastSortTime(),
                                         mapper.GetLastDecomposeTime(), mapper.GetLastDrawTime(),
                                         mapper.GetLastRenderTime()))
    if tets != 71680:
        fail("GetNumberOfTetrahedra() is %d, want 71680" % tets)
    if triangles <= 0:
        fail("GetNumberOfTrianglesDrawn() is %d, want > 0" % triangles)

    # The first frame as it is: no re-render before reading it back.
    pixels = vtkFloatArray()
    window.GetRGBAPixelData(0, 0, WIDTH - 1, HEIGHT - 1, 0, pixels)
    rgba = vtk_to_numpy(pixels).reshape(HEIGHT, WIDTH, 4)
    differing = int(np.count_nonzero(
        np.abs(rgba[..., :3] - np.asarray(background, dtype=np.float32)).max(axis=2) > 4.0 / 255.0))
    print("pixels differing from the background: %.2f%%" % (100.0 * differing / (WIDTH * HEIGHT)))
    if differing < 0.01 * WIDTH * HEIGHT:
        fail("the first frame is (almost) only background")

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.SetInputBufferTypeToRGB()
    grab.Update()

    if not os.path.isfile(args.baseline):
        candidate = os.path.join(out_dir, os.path.basename(args.baseline))
        writer = vtkPNGWriter()
        writer.SetFileName(candidate)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
        fail("no baseline %s; this run's image is %s (check it, then copy it there)"
             % (args.baseline, candidate))

    report_difference(grab.GetOutput(), args.baseline)
    testing = vtkTesting()
    for argument in ("-V", args.baseline, "-T", out_dir):
        testing.AddArgument(argument)
    result = testing.RegressionTest(grab, args.threshold)
    if result != vtkTesting.PASSED:
        fail("the image differs from %s by more than the threshold %g (images in %s)"
             % (args.baseline, args.threshold, out_dir))
    check_volume_image(window, mapper, background)
    print("PASS")
    return 0


def check_volume_image(window, mapper, background):
    """GetLastVolumeImage: empty without CaptureVolumeImage; with it, for both methods and every
    ordering (the A-buffer's resolve included), premultiplied float RGBA, rows bottom first,
    whose composite over the background the window holds rounded to 8 bits."""
    import numpy as np
    from projectedtetra.compare import composite
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import VTK_FLOAT, vtkFloatArray

    if mapper.GetLastVolumeImage().GetNumberOfPoints() != 0:
        fail("GetLastVolumeImage() is not empty with CaptureVolumeImage off")
    mapper.CaptureVolumeImageOn()
    if "CaptureVolumeImage: 1" not in str(mapper):
        fail("PrintSelf does not report CaptureVolumeImage")
    M = type(mapper)
    for method in (M.CLASSIC, M.EXACT):
        for ordering in (M.ORDERING_CENTROID, M.ORDERING_MPVO, M.ORDERING_ORDER_INDEPENDENT):
            mapper.SetMethod(method)
            mapper.SetOrdering(ordering)
            window.Render()
            if mapper.GetLastFrameFellBack():
                window.Render()  # the A-buffer grew from the last frame's count
            label = "%s, %s" % (M.GetMethodName(method),
                                M.GetOrderingName(mapper.GetLastOrderingUsed()))
            image = mapper.GetLastVolumeImage()
            scalars = image.GetPointData().GetScalars()
            if image.GetDimensions() != (WIDTH, HEIGHT, 1) or scalars is None:
                fail("%s: volume image %s, want %d x %d" % (label, image.GetDimensions(), WIDTH,
                                                             HEIGHT))
            if (scalars.GetName() != "VolumeRGBA" or scalars.GetNumberOfComponents() != 4
                    or scalars.GetDataType() != VTK_FLOAT):
                fail("%s: volume image scalars %r, %d components, type %d" % (
                    label, scalars.GetName(), scalars.GetNumberOfComponents(),
                    scalars.GetDataType()))
            volume = vtk_to_numpy(scalars).reshape(HEIGHT, WIDTH, 4).astype(np.float64)
            pixels = vtkFloatArray()
            window.GetRGBAPixelData(0, 0, WIDTH - 1, HEIGHT - 1, 0, pixels)  # bottom first too
            shown = vtk_to_numpy(pixels).reshape(HEIGHT, WIDTH, 4)[..., :3]
            composited = composite(volume, background)
            error = 255.0 * float(np.abs(composited - shown).max())
            alpha = volume[..., 3]
            print("volume image, %s: A in [%.4f, %.4f], largest |composite - window| %.3f/255"
                  % (label, alpha.min(), alpha.max(), error))
            if not (alpha.min() >= 0.0 and 0.05 < alpha.max() <= 1.0 + 1e-6):
                fail("%s: the volume image's A is not an opacity" % label)
            if error > 0.51:
                fail("%s: the window is not the volume image over the background" % label)


def report_difference(image, baseline_path):
    """RMSE / PSNR / largest difference over RGB in [0, 1], for the log."""
    from projectedtetra.compare import Difference
    from projectedtetra.images import read_png, to_numpy

    base = read_png(baseline_path)[..., :3]
    rgb = to_numpy(image)[..., :3]
    if base.shape != rgb.shape:
        print("baseline is %s, image is %s" % (base.shape, rgb.shape))
        return
    d = Difference(rgb, base)
    print("against the baseline: RMSE %.5f, PSNR %.2f dB, largest difference %.4f"
          % (d.rmse, d.psnr, d.max))


if __name__ == "__main__":
    sys.exit(main())
