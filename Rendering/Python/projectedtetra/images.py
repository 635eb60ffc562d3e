"""VTK images to numpy and back, every array with row 0 at the top (VTK's images and OpenGL
have the bottom row first): what a render window shows (colour or depth), the float image of
vtkPTReferenceRenderer, PNG files.

    from projectedtetra import images
    window.Render()
    rgb = images.grab_rgb(window)          # uint8 H x W x 3
    images.write_png("frame.png", rgb)
"""
import numpy as np


def to_numpy(image):
    """A vtkImageData's point scalars as a new array H x W x C (H x W for one component),
    row 0 at the top."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    shape = (h, w) if pixels.ndim == 1 else (h, w, pixels.shape[1])
    return pixels.reshape(shape)[::-1].copy()


def from_numpy(pixels):
    """A vtkImageData W x H x 1 holding `pixels` (H x W or H x W x C, row 0 at the top)."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData

    h, w = pixels.shape[:2]
    components = 1 if pixels.ndim == 2 else pixels.shape[2]
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    array = numpy_to_vtk(np.ascontiguousarray(pixels[::-1]).reshape(-1, components), deep=1)
    image.GetPointData().SetScalars(array)
    return image


def window_image(window, depth=False):
    """The window's back buffer as vtkImageData, as last rendered (no render here): RGB
    unsigned char, or with depth=True the depth buffer (float, [0, 1], 1 where nothing was
    drawn)."""
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    if depth:
        grab.SetInputBufferTypeToZBuffer()
    else:
        grab.SetInputBufferTypeToRGB()
    grab.Update()
    return grab.GetOutput()


def grab_rgb(window):
    """What the window shows, uint8 H x W x 3, row 0 at the top."""
    return to_numpy(window_image(window))


def grab_depth(window):
    """The window's depth buffer, float H x W in [0, 1], row 0 at the top."""
    return to_numpy(window_image(window, depth=True))


def reference_rgba(renderer):
    """vtkPTReferenceRenderer's last image: premultiplied RGBA composited over its
    background (RGB = C + T * background, A = 1 - T), float H x W x 4, row 0 at the top."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    w, h = renderer.GetSize()
    return vtk_to_numpy(renderer.GetImage()).reshape(h, w, 4)


def read_png(path):
    """A PNG's pixels, uint8 H x W x C (C = 3 for RGB, 4 with alpha), row 0 at the top."""
    from vtkmodules.vtkIOImage import vtkPNGReader

    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return to_numpy(reader.GetOutput())


def write_png(path, pixels):
    """Writes uint8 H x W x C (C = 1, 3 or 4), row 0 at the top, as a PNG."""
    from vtkmodules.vtkIOImage import vtkPNGWriter

    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(from_numpy(pixels))
    writer.Write()
