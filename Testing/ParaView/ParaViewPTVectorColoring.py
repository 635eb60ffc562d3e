"""Colouring by a vector array in ParaView: our mode renders what the colour
menu picks, as ParaView's own volume modes do (issue: it always drew
component 0 against the range ParaView set for the magnitude).

    pvbatch ParaViewPTVectorColoring.py --plugin PLUGIN.so -T TEMPDIR

A tetrahedralized Wavelet carries a vector array V = (RTData, 300 - RTData,
RTData / 2) and, as scalar arrays, its magnitude |V| and its Y component.
With one colour map and opacity range, the image coloured by V with
Magnitude must equal the image coloured by |V|, and V with Y the image
coloured by V_Y: mean difference at most 0.5/255 and no pixel more than
4/255 apart (the scalar arrays are the Calculator's float values, ours the
norm taken in double of V's float components, so colours can differ by a
rounding step). Measured: identical images (0/255). Before the fix (component
0 always): Magnitude mean 33/255, largest 234/255; Y mean 17/255, largest 169/255.
"""
import argparse
import os

import numpy as np
from paraview.simple import (Calculator, ColorBy, GetColorTransferFunction,
                             GetOpacityTransferFunction, LoadPlugin, Render, Wavelet)
from ptparaviewtest import check, finish, volume_view

PT_MODE = "Projected Tetrahedra (Shirley-Tuchman)"

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("-T", dest="tempdir", required=True)
args = parser.parse_args()
LoadPlugin(args.plugin, ns=globals())

source = Wavelet(WholeExtent=[-8, 7, -8, 7, -8, 7])
vector = Calculator(Input=source, ResultArrayName="V",
                    Function="RTData*iHat + (300-RTData)*jHat + 0.5*RTData*kHat")
magnitude = Calculator(Input=vector, ResultArrayName="Vmag", Function="mag(V)")
component = Calculator(Input=magnitude, ResultArrayName="Vy", Function="V_Y")
tets = TetrahedralizeShirleyTuchman(Input=component)  # noqa: F821 (the plugin's filter)
tets.UpdatePipeline()


def image(view, display, colouring, lo, hi, name):
    """The view coloured as `colouring` says, one colour map range; RGB (H, W, 3) int."""
    from paraview.simple import SaveScreenshot
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    ColorBy(display, colouring)
    array = colouring[1]
    lut = GetColorTransferFunction(array)
    if len(colouring) > 2:
        lut.VectorMode = "Magnitude" if colouring[2] == "Magnitude" else "Component"
        lut.VectorComponent = {"Magnitude": 0, "X": 0, "Y": 1, "Z": 2}[colouring[2]]
    lut.ApplyPreset("Cool to Warm", True)
    lut.RescaleTransferFunction(lo, hi)
    GetOpacityTransferFunction(array).RescaleTransferFunction(lo, hi)
    Render(view)
    path = os.path.join(args.tempdir, "ParaViewPTVectorColoring_%s.png" % name)
    SaveScreenshot(path, view, ImageResolution=[300, 300], TransparentBackground=0)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
    return pixels.astype(np.int32)


view, display, _ = volume_view(tets, "POINTS", PT_MODE)
check(display.SelectMapper == PT_MODE, "our mode is selected")
for menu, scalar in (("Magnitude", "Vmag"), ("Y", "Vy")):
    lo, hi = tets.PointData[scalar].GetRange()
    as_vector = image(view, display, ("POINTS", "V", menu), lo, hi, "V_" + menu)
    as_scalar = image(view, display, ("POINTS", scalar), lo, hi, scalar)
    diff = np.abs(as_vector - as_scalar)
    lit = float((as_scalar > 3).any(axis=1).mean())
    print("V coloured by %s against %s: mean %.3f/255, largest %d/255, %.1f%% of the image lit"
          % (menu, scalar, diff.mean(), diff.max(), 100 * lit))
    check(lit > 0.05, "the volume is drawn coloured by %s" % scalar)
    check(diff.mean() <= 0.5 and diff.max() <= 4,
          "V with %s renders as %s (mean %.3f/255 <= 0.5, largest %d/255 <= 4)"
          % (menu, scalar, diff.mean(), diff.max()))
finish()
