"""ParaView tests of the Projected Tetrahedra plugin, run by pvbatch.

    pvbatch ParaViewPTVolume.py --plugin PLUGIN.so -V BASELINE.png -T TEMPDIR
        [--scene wavelet|binarystar] [--name NAME] [--parallel N]
        [--threshold T] [--max-mean-difference M]

Loads the plugin and renders with the mode "Projected Tetrahedra
(Shirley-Tuchman)" of the Volume representation at a fixed size and camera,
then compares the image with BASELINE: vtkTesting's regression test (the
image and any difference are left in TEMPDIR) and a bound M on the mean
absolute difference per RGB value.

--scene wavelet (default): a 20^3 Wavelet through ParaView's Tetrahedralize.
  Also checks the mode list (SelectMapper), the exposed mapper properties and
  that they reach the vtkPTVolumeMapper, that VTK's own modes still render,
  and that structured grids get the mode too.
--scene binarystar: the paper's scene through the plugin's own proxies,
  "Binary Star (Shirley-Tuchman)" and "Tetrahedralize (Shirley-Tuchman)",
  with the transfer function and camera of vtkPTBuiltInScene, at the size of
  the VTK-level test (Testing/Rendering), whose baseline it is compared
  with: ParaView feeds the same mapper and must give the same image.
--parallel N (under mpiexec -n N): checks there are N ranks, renders and
  compares (IceT composites the ranks' pieces in visibility order).

A baseline is made from a run whose image was checked by eye: run with a
missing -V file, look at TEMPDIR/NAME.png and copy it to Testing/Baseline/.
Fails (a Python exception, exit status 1) when a check fails.
"""
import argparse
import os

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403 (pvbatch test script)
from ptparaviewtest import check, finish

PT_MODE = "Projected Tetrahedra (Shirley-Tuchman)"
VTK_MODES = ["Projected tetra", "Z sweep", "Bunyk ray cast", "Resample To Image"]

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("-V", dest="baseline", required=True)
parser.add_argument("-T", dest="tempdir", required=True)
parser.add_argument("--scene", choices=["wavelet", "binarystar"], default="wavelet")
parser.add_argument("--name", default="ParaViewPTVolume")
parser.add_argument("--parallel", type=int, default=0)
parser.add_argument("--threshold", type=float, default=10.0)
# vtkTesting (VTK 9.2's vtkImageDifference) forgives small per-pixel
# differences and 2-pixel shifts; on soft volume images it even passes VTK's
# own projected tetra against ours. So the mean absolute difference per RGB
# value (0..255) is bounded too.
parser.add_argument("--max-mean-difference", type=float, default=1.0)
args = parser.parse_args()

def note(message):
    print("      " + message)


class Finished(Exception):
    """Ends the checks early."""


def read_rgb(path):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    return image.GetDimensions(), vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(float)


def mean_abs_difference(path_a, path_b):
    """Mean absolute difference of two PNGs per RGB value (0..255)."""
    dims_a, a = read_rgb(path_a)
    dims_b, b = read_rgb(path_b)
    if dims_a != dims_b:
        return float("inf")
    return float(abs(a - b).mean())


def foreground_fraction(path, background):
    """Fraction of pixels that differ from the background colour."""
    _, rgb = read_rgb(path)
    bg = [round(255 * c) for c in background]
    return float((abs(rgb - bg) > 3).any(axis=1).mean())


def client_object(display, exposed_property):
    """The local VTK object of the subproxy that owns an exposed property."""
    return display.SMProxy.GetProperty(exposed_property).GetParent().GetClientSideObject()


class Scene:
    def __init__(self, size, background):
        self.size = size
        self.background = background
        self.view = CreateView("RenderView")
        self.view.ViewSize = size
        self.view.OrientationAxesVisibility = 0
        self.view.UseColorPaletteForBackground = 0
        self.view.Background = background
        self.view.UseFXAA = 0

    def set_camera(self, position, focal_point, view_up, view_angle):
        # paraview.simple resets the camera on the session's first Render():
        # render once before placing it.
        Render(self.view)
        self.view.CameraPosition = position
        self.view.CameraFocalPoint = focal_point
        self.view.CameraViewUp = view_up
        self.view.CameraViewAngle = view_angle
        self.view.CameraParallelProjection = 0

    def screenshot(self, name):
        path = os.path.join(args.tempdir, name + ".png")
        Render(self.view)
        SaveScreenshot(path, self.view, ImageResolution=self.size, TransparentBackground=0)
        return path


def show_volume(source, scene, array):
    display = Show(source, scene.view)
    display.SetRepresentationType("Volume")
    ColorBy(display, ("POINTS", array))
    return display


def check_mapper_drew(display, scene, image, wrapping):
    """Our mapper is the active one, drew triangles, and the image shows it."""
    volume_repr = client_object(display, "SelectMapper")
    mapper = client_object(display, "Method")
    active = volume_repr.GetActiveVolumeMapper()
    check(active is not None and active.GetClassName() == "vtkPTVolumeMapper",
          "active volume mapper is vtkPTVolumeMapper (got %s)"
          % (active.GetClassName() if active else None))
    check(active is mapper, "the registered mapper is the PTVolumeMapper subproxy's object")
    if wrapping:
        ntets = mapper.GetNumberOfTetrahedra()
        ntris = mapper.GetNumberOfTrianglesDrawn()
        note("mapper drew %d triangles from %d tetrahedra (this rank)" % (ntris, ntets))
        check(ntets > 0 and ntris > 0, "vtkPTVolumeMapper drew triangles")
    fg = foreground_fraction(image, scene.background)
    note("%.1f%% of the image is not background" % (100 * fg))
    check(fg > 0.02, "our mode draws something")
    return volume_repr, mapper


def compare_with_baseline(image):
    if not os.path.exists(args.baseline):
        check(False, "no baseline %s: the image is in %s; if it looks right, copy it there"
              % (args.baseline, image))
        return
    from vtkmodules.vtkTestingRendering import vtkTesting

    testing = vtkTesting()
    for a in ("-V", args.baseline, "-T", args.tempdir):
        testing.AddArgument(a)
    result = testing.RegressionTest(image, args.threshold)
    check(result == vtkTesting.PASSED, "image %s matches baseline %s (vtkTesting threshold %g)"
          % (image, args.baseline, args.threshold))
    mean = mean_abs_difference(image, args.baseline)
    check(mean <= args.max_mean_difference,
          "mean absolute difference to the baseline %.3f <= %g" % (mean, args.max_mean_difference))


def wavelet_scene(wrapping):
    wavelet = Wavelet(WholeExtent=[-10, 9, -10, 9, -10, 9])  # 20^3 points
    tets = Tetrahedralize(Input=wavelet)
    scene = Scene([400, 400], [0.12, 0.12, 0.16])
    display = show_volume(tets, scene, "RTData")
    check(display.GetXMLName() == "UnstructuredGridRepresentation",
          "unstructured grid shown with UnstructuredGridRepresentation (got %s)"
          % display.GetXMLName())

    lut = GetColorTransferFunction("RTData")
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.RGBPoints = [37.0, 0.23, 0.30, 0.75,
                     120.0, 0.40, 0.80, 0.90,
                     200.0, 0.95, 0.85, 0.35,
                     277.0, 0.70, 0.02, 0.15]
    pwf = GetOpacityTransferFunction("RTData")
    # Two thin shells of opacity (RTData near 140 and near 235): structure
    # that an image comparison can see, unlike a smooth ramp.
    pwf.Points = [37.0, 0.0, 0.5, 0.0,
                  120.0, 0.0, 0.5, 0.0,
                  140.0, 0.35, 0.5, 0.0,
                  160.0, 0.0, 0.5, 0.0,
                  215.0, 0.0, 0.5, 0.0,
                  235.0, 0.8, 0.5, 0.0,
                  255.0, 0.0, 0.5, 0.0,
                  277.0, 0.0, 0.5, 0.0]
    display.ScalarOpacityUnitDistance = 1.0

    view = scene.view
    scene.set_camera([34.0, 22.0, 44.0], [-0.5, -0.5, -0.5], [0.0, 1.0, 0.0], 30.0)

    # --- the mode list and the exposed properties ------------------------------
    modes = list(display.GetProperty("SelectMapper").Available)
    note("Volume Rendering Mode list: %s" % modes)
    check(PT_MODE in modes, "SelectMapper lists '%s'" % PT_MODE)
    check(all(m in modes for m in VTK_MODES), "SelectMapper still lists VTK's modes %s" % VTK_MODES)
    check(modes.count(PT_MODE) == 1, "'%s' listed once" % PT_MODE)

    display.SelectMapper = PT_MODE
    check(display.SelectMapper == PT_MODE, "SelectMapper set to our mode")
    for name, values, default in (("Method", ["Classic (1990)", "Exact"], "Classic (1990)"),
                                  ("IntegrationForm", ["Exponential", "Linear"], "Exponential"),
                                  ("OpacityModel", ["VTK", "Linear Tau"], "VTK"),
                                  ("Ordering", ["Automatic", "Centroid", "MPVO",
                                                "Order Independent (A-buffer)"], "Automatic")):
        prop = display.GetProperty(name)
        check(prop is not None and list(prop.Available) == values,
              "%s exposed with values %s" % (name, values))
        check(prop is not None and display.GetPropertyValue(name) == default,
              "%s defaults to %s" % (name, default))
    check(display.GetProperty("CellScalarsToPoints") is not None, "CellScalarsToPoints exposed")

    # The properties the panel makes widgets for, in order: none twice.
    from paraview.modules.vtkRemotingServerManager import vtkSMOrderedPropertyIterator

    it = vtkSMOrderedPropertyIterator()
    it.SetProxy(display.SMProxy)
    it.Begin()
    names = []
    while not it.IsAtEnd():
        names.append(it.GetKey())
        it.Next()
    check(len(names) == len(set(names)), "no property appears twice in the panel's property list")
    registration = display.SMProxy.GetProperty("PTVolumeMapperRegistration")
    check(registration is not None and registration.GetPanelVisibility() == "never",
          "registration helper property hidden from the panel")

    # --- our mode: render and compare with the baseline --------------------------
    image = scene.screenshot(args.name)
    volume_repr, mapper = check_mapper_drew(display, scene, image, wrapping)
    compare_with_baseline(image)
    if args.parallel:
        return  # the rest is the plugin mechanism, covered in serial

    # --- the mapper's properties reach vtkPTVolumeMapper -------------------------
    # (Linear together with LinearTau is close to Exponential with VTK where the
    # thickness is near the unit distance, so each is changed on its own.)
    for name, value, getter in (("Method", "Exact", "GetMethod"),
                                ("IntegrationForm", "Linear", "GetIntegrationForm"),
                                ("OpacityModel", "Linear Tau", "GetOpacityModel")):
        display.SetPropertyWithName(name, value)
        changed = scene.screenshot(args.name + "_" + value.replace(" ", ""))
        check(getattr(mapper, getter)() == 1, "%s=%s set on the mapper" % (name, value))
        difference = mean_abs_difference(image, changed)
        note("%s=%s: mean difference to the default image %.2f" % (name, value, difference))
        check(difference > 0.5, "%s=%s changes the image" % (name, value))
        display.SetPropertyWithName(name, 0)
        Render(view)
        check(getattr(mapper, getter)() == 0, "%s back to its default on the mapper" % name)

    # --- VTK's own modes still work -----------------------------------------------
    display.SelectMapper = "Projected tetra"
    vtk_image = scene.screenshot(args.name + "_vtk_projected_tetra")
    active = volume_repr.GetActiveVolumeMapper()
    check(active is not None and active.IsA("vtkProjectedTetrahedraMapper"),
          "'Projected tetra' selects VTK's vtkProjectedTetrahedraMapper (got %s)"
          % (active.GetClassName() if active else None))
    check(foreground_fraction(vtk_image, scene.background) > 0.05, "'Projected tetra' draws something")
    note("mean difference ours vs VTK's projected tetra: %.2f" % mean_abs_difference(image, vtk_image))

    display.SelectMapper = "Resample To Image"
    Render(view)
    active = volume_repr.GetActiveVolumeMapper()
    check(active is not None and not active.IsA("vtkPTVolumeMapper"),
          "'Resample To Image' renders with VTK's mapper (got %s)"
          % (active.GetClassName() if active else None))

    display.SelectMapper = PT_MODE
    again = scene.screenshot(args.name + "_again")
    check(mean_abs_difference(image, again) < 0.5, "back to our mode: same image as before")

    # --- structured grids: StructuredGridRepresentation gets the mode too ------
    Hide(tets, view)
    grid = Transform(Input=Wavelet(WholeExtent=[-5, 4, -5, 4, -5, 4]))
    grid_display = show_volume(grid, scene, "RTData")
    check(grid_display.GetXMLName() == "StructuredGridRepresentation",
          "structured grid shown with StructuredGridRepresentation (got %s)"
          % grid_display.GetXMLName())
    check(PT_MODE in list(grid_display.GetProperty("SelectMapper").Available),
          "structured grid SelectMapper lists our mode")
    grid_display.SelectMapper = PT_MODE
    ResetCamera(view)
    grid_image = scene.screenshot(args.name + "_structured")
    active = client_object(grid_display, "SelectMapper").GetActiveVolumeMapper()
    check(active is not None and active.GetClassName() == "vtkPTVolumeMapper",
          "structured grid rendered by vtkPTVolumeMapper")
    check(foreground_fraction(grid_image, scene.background) > 0.02,
          "structured grid: our mode draws something")


def binary_star_scene(wrapping):
    if not check(wrapping, "projectedtetra importable (the scene comes from vtkPTBuiltInScene)"):
        return
    from projectedtetra import vtkPTBuiltInScene
    from vtkmodules.vtkRenderingCore import vtkCamera, vtkVolumeProperty

    star = BinaryStarShirleyTuchman()
    tets = TetrahedralizeShirleyTuchman(Input=star)
    tets.UpdatePipeline()
    info = tets.GetDataInformation()
    check(info.GetDataSetTypeAsString() == "vtkUnstructuredGrid" and info.GetNumberOfCells() == 71680,
          "Binary Star -> Tetrahedralize (Shirley-Tuchman): 71680 tetrahedra (got %s, %d)"
          % (info.GetDataSetTypeAsString(), info.GetNumberOfCells()))

    background = [0.0, 0.0, 0.0]
    vtkPTBuiltInScene.GetBackground(background)
    scene = Scene([400, 300], background)
    display = show_volume(tets, scene, "density")
    display.SelectMapper = PT_MODE

    # The built-in scene's transfer function, node for node.
    prop = vtkVolumeProperty()
    vtkPTBuiltInScene.ConfigureProperty(prop)
    ctf, otf = prop.GetRGBTransferFunction(0), prop.GetScalarOpacity(0)
    lut = GetColorTransferFunction("density")
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.RGBPoints = []
    rgb_points, node = [], [0.0] * 6
    for i in range(ctf.GetSize()):
        ctf.GetNodeValue(i, node)
        rgb_points += node[:4]
    lut.RGBPoints = rgb_points
    points, node = [], [0.0] * 4
    for i in range(otf.GetSize()):
        otf.GetNodeValue(i, node)
        points += node
    GetOpacityTransferFunction("density").Points = points
    display.ScalarOpacityUnitDistance = prop.GetScalarOpacityUnitDistance()

    camera = vtkCamera()
    vtkPTBuiltInScene.ConfigureCamera(camera, info.GetBounds(), False)
    scene.set_camera(camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp(),
                     camera.GetViewAngle())

    image = scene.screenshot(args.name)
    check_mapper_drew(display, scene, image, wrapping)
    compare_with_baseline(image)


def main():
    LoadPlugin(args.plugin, remote=False, ns=globals())
    # The build tree's Python wrapping (on PYTHONPATH) gives the mapper's
    # counters and the built-in scene.
    try:
        import projectedtetra  # noqa: F401

        wrapping = True
    except ImportError:
        wrapping = False
        note("projectedtetra not importable: the mapper's counters are not checked")

    if args.parallel:
        ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
        if not check(ranks == args.parallel, "running on %d ranks (got %d)" % (args.parallel, ranks)):
            raise Finished()

    # paraview.simple names functions after the proxies' labels.
    check("BinaryStarShirleyTuchman" in globals(),
          "source 'Binary Star (Shirley-Tuchman)' available as BinaryStarShirleyTuchman()")
    check("TetrahedralizeShirleyTuchman" in globals(),
          "filter 'Tetrahedralize (Shirley-Tuchman)' available as TetrahedralizeShirleyTuchman()")

    if args.scene == "wavelet":
        wavelet_scene(wrapping)
    else:
        binary_star_scene(wrapping)


try:
    main()
except Finished:
    pass
finish()  # raises when a check failed (never sys.exit() under pvbatch)
