"""What the ParaView test scripts (ParaViewPTVolume, ParaViewPTPanel,
ParaViewPTClientServer) share: checks, the final report, a black-background
view, and how much of an image is not background."""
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
