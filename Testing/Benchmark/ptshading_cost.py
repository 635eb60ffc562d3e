#!/usr/bin/env python3
"""Shading's cost: shaded against plain frame time, interleaved in one window.

usage: ptshading_cost.py builtin density METHOD FRAMES
       ptshading_cost.py MESH ARRAY METHOD FRAMES TF_JSON

Two vtkVolumes of one mesh in one 512x512 offscreen window, one with
vtkPTVolumeMapper::SetShade(1) (Ambient 0.2, Diffuse 0.7, Specular 0.3,
SpecularPower 20; the renderer's headlight), made visible in turn, the camera
turned by 0.5 degree every second frame so that both see the same views; the
median frame time and draw stage of each (the first two frames, compiling,
are left out). METHOD: classic or exact. The numbers in README.md
("Shading") come from it. Run with the system Python, PYTHONPATH = the
build's site-packages, under a display (Xvfb).
"""
import statistics
import sys
import time

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL factory overrides)
import projectedtetra as pt
from projectedtetra.scene import read_dataset, tetrahedra
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume, vtkVolumeProperty

path, array, method, n = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
if path == "builtin":
    mesh = pt.vtkPTBuiltInScene.NewMesh(); mesh.GetPointData().SetActiveScalars("density")
    prop = vtkVolumeProperty(); pt.vtkPTBuiltInScene.ConfigureProperty(prop)
else:
    mesh = tetrahedra(read_dataset(path)); mesh.GetPointData().SetActiveScalars(array)
    import json
    from projectedtetra.scene import property_from_tf
    prop = property_from_tf(json.load(open(sys.argv[5])))
ren = vtkRenderer(); win = vtkRenderWindow(); win.SetOffScreenRendering(1); win.SetSize(512, 512); win.AddRenderer(ren)
vols = []
for shade in (0, 1):
    m = pt.vtkPTVolumeMapper(); m.SetInputData(mesh); m.SetMethod(pt.vtkPTVolumeMapper.GetMethodFromName(method))
    m.SynchronizeTimingOn(); m.SetShade(shade); m.SetShadeAmbient(0.2); m.SetShadeSpecular(0.3); m.SetShadeSpecularPower(20)
    v = vtkVolume(); v.SetMapper(m); v.SetProperty(prop); ren.AddVolume(v); vols.append(v)
if path == "builtin":
    pt.vtkPTBuiltInScene.ConfigureCamera(ren.GetActiveCamera(), mesh.GetBounds())
else:
    ren.ResetCamera(); ren.GetActiveCamera().Azimuth(30); ren.GetActiveCamera().Elevation(20); ren.ResetCameraClippingRange()
times = {0: [], 1: []}; draw = {0: [], 1: []}
for f in range(2 * n + 2):
    k = f % 2
    for j, v in enumerate(vols):
        v.SetVisibility(j == k)
    ren.GetActiveCamera().Azimuth(0.5 if k == 0 else 0.0)
    t = time.perf_counter(); win.Render(); win.WaitForCompletion(); dt = time.perf_counter() - t
    if f >= 2:
        times[k].append(dt); draw[k].append(vols[k].GetMapper().GetLastDrawTime())
for k, name in ((0, "plain"), (1, "shaded")):
    print("%s %s: median frame %.3f s (min %.3f max %.3f), draw %.3f s, n=%d" % (method, name, statistics.median(times[k]), min(times[k]), max(times[k]), statistics.median(draw[k]), len(times[k])))
