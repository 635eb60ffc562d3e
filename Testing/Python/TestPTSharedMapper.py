#!/usr/bin/env python3
"""One mapper in two render windows (issue #12 item 11).

Each window's frame releases the other context's objects. They were deleted
with the new context current, which raised OpenGL errors every other frame
(vtkOpenGLFramebufferObject: "failed at glGenFramebuffers ... Invalid
value"). Here the two windows render in turn, four frames each, for both
methods and with the A-buffer: no error or warning may reach VTK's output
window, and every frame of each window must equal that window's first
(float image of the volume, largest difference 1e-6), and the first frames
of the two windows must equal each other (same camera and size).

Run with /usr/bin/python3 (PYTHONPATH = the build's site-packages) under a
display. Exit status 0 pass, 1 fail.
"""
import sys

import numpy as np
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factories)
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkVolume, vtkVolumeProperty

import projectedtetra as pt
from projectedtetra.images import to_numpy


def main():
    mesh = pt.vtkPTBuiltInScene.NewMesh()
    prop = vtkVolumeProperty()
    pt.vtkPTBuiltInScene.ConfigureProperty(prop)
    failures = 0
    for method, ordering in ((pt.vtkPTVolumeMapper.CLASSIC, pt.vtkPTVolumeMapper.ORDERING_MPVO),
                             (pt.vtkPTVolumeMapper.EXACT, pt.vtkPTVolumeMapper.ORDERING_MPVO),
                             (pt.vtkPTVolumeMapper.CLASSIC,
                              pt.vtkPTVolumeMapper.ORDERING_ORDER_INDEPENDENT),
                             (pt.vtkPTVolumeMapper.EXACT,
                              pt.vtkPTVolumeMapper.ORDERING_ORDER_INDEPENDENT)):
        mapper = pt.vtkPTVolumeMapper()
        mapper.SetInputData(mesh)
        mapper.SetMethod(method)
        mapper.SetOrdering(ordering)
        mapper.CaptureVolumeImageOn()
        windows = []
        for _ in range(2):
            volume = vtkVolume()
            volume.SetMapper(mapper)
            volume.SetProperty(prop)
            renderer = vtkRenderer()
            renderer.AddVolume(volume)
            pt.vtkPTBuiltInScene.ConfigureCamera(renderer.GetActiveCamera(), mesh.GetBounds())
            window = vtkRenderWindow()
            window.SetOffScreenRendering(1)
            window.SetMultiSamples(0)
            window.SetSize(120, 100)
            window.AddRenderer(renderer)
            windows.append(window)
        log = vtkStringOutputWindow()  # what VTK says from here on
        vtkOutputWindow.SetInstance(log)
        first = [None, None]
        largest = 0.0
        for _ in range(4):
            for k, window in enumerate(windows):
                window.Render()
                image = to_numpy(mapper.GetLastVolumeImage()).astype(np.float64)
                if first[k] is None:
                    first[k] = image
                largest = max(largest, float(np.abs(image - first[k]).max()))
        between = float(np.abs(first[0] - first[1]).max())
        said = log.GetOutput().strip()
        label = "%s, %s" % (pt.vtkPTVolumeMapper.GetMethodName(method),
                            pt.vtkPTVolumeMapper.GetOrderingName(ordering))
        ok = not said and largest <= 1e-6 and between <= 1e-6 and first[0][..., 3].max() > 0.5
        print("%s %s: frames differ by %.2e, windows by %.2e%s"
              % ("ok:  " if ok else "FAIL:", label, largest, between,
                 (", output window said:\n" + said[:2000]) if said else ""))
        failures += 0 if ok else 1
        for window in windows:
            window.Finalize()
    print("TestPTSharedMapper: %d failure(s)" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
