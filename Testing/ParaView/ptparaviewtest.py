"""What the ParaView test scripts (ParaViewPTVolume, ParaViewPTPanel,
ParaViewPTClientServer, ParaViewPTBlendMode, ParaViewPTShade,
ParaViewPTIsosurfaces) share: checks, the final report, a black-background
view, how much of an image is not background, the mapper's float image, and
the same scene drawn by vtkPTVolumeMapper outside ParaView."""
import os

failures = []


def check(condition, message):
    print(("ok    " if condition else "FAIL  ") + message, flush=True)
    if not condition:
        failures.append(message)
    return condition


def finish():
    """Raises when a check failed (exit status 1); never sys.exit(): pvbatch
    would exit() from inside the script, before the session releases its
    render windows (X error GLXBadContext, status 1)."""
    if failures:
        print("%d check(s) failed:" % len(failures))
        for f in failures:
            print("  " + f)
        raise RuntimeError("%d check(s) failed" % len(failures))
    print("all checks passed")


def volume_view(source, association, mode, size=(300, 300)):
    """source shown as Volume coloured by RTData, with the given mode, camera reset."""
    from paraview.simple import ColorBy, CreateView, Render, Show

    view = CreateView("RenderView")
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    display = Show(source, view)
    display.SetRepresentationType("Volume")
    ColorBy(display, (association, "RTData"))
    modes = list(display.GetProperty("SelectMapper").Available)
    display.SelectMapper = mode
    Render(view)
    view.ResetCamera()
    return view, display, modes


def screenshot_foreground(view, path, size=(300, 300)):
    """Saves the view to path; the fraction of its pixels that are not the black background."""
    from paraview.simple import SaveScreenshot
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    SaveScreenshot(path, view, ImageResolution=list(size), TransparentBackground=0)
    if not os.path.exists(path):
        return 0.0
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    rgb = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
    return float((rgb > 3).any(axis=1).mean())


def volume_image(mapper):
    """A vtkPTVolumeMapper's premultiplied float RGBA of its last frame
    (CaptureVolumeImage on), row 0 at the top."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    image = mapper.GetLastVolumeImage()
    w, h = image.GetDimensions()[:2]
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 4)[::-1].astype(float)


def python_api_image(view_mapper, renderer, prop, method, size, configure=None, lights=False):
    """What vtkPTVolumeMapper draws outside ParaView (the Python API) for the view's input
    (RTData point scalars), with prop, method and the view renderer's camera (and its lights
    and two-sided lighting when lights is true); configure(mapper) sets anything else. Its
    float image, row 0 at the top. Import after LoadPlugin (the plugin's libraries)."""
    import projectedtetra
    from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkVolume

    ours = projectedtetra.vtkPTVolumeMapper()
    ours.SetInputData(view_mapper.GetInput())
    ours.SetScalarModeToUsePointFieldData()
    ours.SelectScalarArray("RTData")
    ours.SetMethod(method)
    if configure:
        configure(ours)
    ours.CaptureVolumeImageOn()
    volume = vtkVolume()
    volume.SetMapper(ours)
    volume.SetProperty(prop)
    ren = vtkRenderer()
    ren.SetBackground(0, 0, 0)
    ren.AddVolume(volume)
    ren.SetActiveCamera(renderer.GetActiveCamera())
    if lights:
        ren.SetTwoSidedLighting(renderer.GetTwoSidedLighting())
        view_lights = renderer.GetLights()
        view_lights.InitTraversal()
        for _ in range(view_lights.GetNumberOfItems()):
            ren.AddLight(view_lights.GetNextItem())
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*size)
    window.AddRenderer(ren)
    window.Render()
    image = volume_image(ours)
    window.Finalize()
    return image
