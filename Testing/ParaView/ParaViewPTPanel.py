"""The plugin's mode as a ParaView user meets it, run by pvbatch.

    pvbatch ParaViewPTPanel.py --plugin PLUGIN.so -T TEMPDIR --part celldata|panel

--part celldata: a tetrahedralized Wavelet whose only RTData is a cell
  array, coloured by it and shown as Volume with our mode, with nothing
  else set: the volume is drawn (the image is not background) by
  vtkPTVolumeMapper. ctest fails the run on any error or warning printed
  (before, the mapper refused cell scalars with an error on every render).
--part panel: what the properties panel is built from: our properties in
  the group labelled like ParaView's "Volume Rendering" (5.11's panel puts
  groups of one label under one header), each one's visibility hints
  (all: our mode selected; Integration Form: classic only; A-buffer budget:
  the orderings that may use the A-buffer; Image Sample Distance: with
  auto-adjustment off, its minimum and maximum: on; Grid Bars Color and
  Width: Grid Bars above 0), every property's Documentation (tooltip and
  help), the grid bars reaching the mapper and drawn, the entry texts,
  numbers still accepted for them, and the read-only properties after a
  render.
The mapper's own getters need the build tree's Python package on PYTHONPATH
(ctest sets it).
Fails (a Python exception, exit status 1) when a check fails.
"""
import argparse
import os

from paraview.simple import (GetColorTransferFunction, LoadPlugin, PointDatatoCellData, Render,
                             Tetrahedralize, Wavelet)
from ptparaviewtest import check, finish, screenshot_foreground, volume_view

PT_MODE = "Projected Tetrahedra (Shirley-Tuchman)"
GROUP = "Volume Rendering"

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("-T", dest="tempdir", required=True)
parser.add_argument("--part", choices=["celldata", "panel"], required=True)
args = parser.parse_args()

def volume(association):
    """A 16^3 tetrahedralized Wavelet shown as Volume with our mode."""
    source = Wavelet(WholeExtent=[-8, 7, -8, 7, -8, 7])
    if association == "CELLS":
        source = PointDatatoCellData(Input=source)  # RTData is then a cell array only
    tets = Tetrahedralize(Input=source)
    GetColorTransferFunction("RTData").RescaleTransferFunction(37.0, 277.0)
    view, display, _ = volume_view(tets, association, PT_MODE)
    return view, display


def screenshot(view, name):
    return screenshot_foreground(view, os.path.join(args.tempdir, name + ".png"))


def mapper_of(display):
    """The vtkPTVolumeMapper (its Python wrapping: the build tree's projectedtetra on PYTHONPATH)."""
    import projectedtetra  # noqa: F401

    return display.SMProxy.GetProperty("Method").GetParent().GetClientSideObject()


def cell_data():
    view, display = volume("CELLS")
    check(display.ColorArrayName[0] == "CELLS", "coloured by the cell array RTData")
    check(display.GetPropertyValue("CellScalarsToPoints") == 1,
          "Cell Scalars To Points is on by default in ParaView")
    fg = screenshot(view, "ParaViewPTCellData")
    check(fg > 0.05, "the volume is drawn (%.1f%% of the image is not background)" % (100 * fg))
    mapper = mapper_of(display)
    check(mapper.GetNumberOfTetrahedra() == 5 * 15 ** 3,
          "vtkPTVolumeMapper drew the %d tetrahedra (got %d)"
          % (5 * 15 ** 3, mapper.GetNumberOfTetrahedra()))


def decorators(prop):
    """(property, value(s)) of the visibility GenericDecorators in a property's hints."""
    found = []
    hints = prop.GetHints() if prop is not None else None
    for i in range(hints.GetNumberOfNestedElements() if hints else 0):
        e = hints.GetNestedElement(i)
        if e.GetName() == "PropertyWidgetDecorator" and e.GetAttribute("type") == "GenericDecorator":
            found.append((e.GetAttribute("property"), e.GetAttribute("value") or e.GetAttribute("values")))
    return found


def red_pixels(path):
    """The fraction of a PNG's pixels that are red (lit red bars: R > 60, G and B < 10)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    rgb = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    return float(((rgb[:, 0] > 60) & (rgb[:, 1] < 10) & (rgb[:, 2] < 10)).mean())


def inverse_decorator(prop):
    """True when the property's visibility GenericDecorator is inverted (shown unless equal)."""
    hints = prop.GetHints()
    for i in range(hints.GetNumberOfNestedElements() if hints else 0):
        e = hints.GetNestedElement(i)
        if e.GetName() == "PropertyWidgetDecorator" and e.GetAttribute("inverse") == "1":
            return True
    return False


def panel():
    view, display = volume("POINTS")
    proxy = display.SMProxy

    # --- groups: ours has ParaView's label, so the panel shows one header -----
    groups = {}
    for i in range(proxy.GetNumberOfPropertyGroups()):
        group = proxy.GetPropertyGroup(i)
        for j in range(group.GetNumberOfProperties()):
            groups.setdefault(proxy.GetPropertyName(group.GetProperty(j)), []).append(group.GetXMLLabel())
    ours = ["Method", "BlendMode", "AverageIPScalarRange", "IntegrationForm", "OpacityModel",
            "Ordering", "ABufferMemoryBudget", "CellScalarsToPoints", "GridBars", "GridBarsColor",
            "GridBarsWidth", "AutoAdjustSampleDistances",
            "ImageSampleDistance", "MinimumImageSampleDistance", "MaximumImageSampleDistance",
            "LastOrderingUsed", "LastFrameFellBack", "LastOrderVerified",
            "LastNumberOfOrderViolations", "NumberOfTetrahedra",
            "LastNumberOfCellsInCycles", "LastSortTime", "LastDecomposeTime", "LastDrawTime",
            "LastRenderTime", "LastImageSampleDistance"]
    check(groups.get("SelectMapper") == [GROUP], "Select Mapper is in ParaView's group '%s'" % GROUP)
    for name in ours:
        check(groups.get(name) == [GROUP], "%s in a group labelled '%s' (got %s)"
              % (name, GROUP, groups.get(name)))

    # --- visibility hints: one per property, where it acts ---------------------
    check(decorators(proxy.GetProperty("IntegrationForm")) == [("Method", "0")],
          "Integration Form shown for Method = Classic (0) only")
    check(decorators(proxy.GetProperty("AverageIPScalarRange")) == [("BlendMode", "3")],
          "Average IP Scalar Range shown for Blend Mode = Average Intensity (3) only")
    check(decorators(proxy.GetProperty("ABufferMemoryBudget")) == [("Ordering", "0 3")],
          "A-buffer budget shown for Automatic and Order Independent only")
    check(decorators(proxy.GetProperty("ImageSampleDistance")) == [("AutoAdjustSampleDistances", "0")],
          "Image Sample Distance shown with auto-adjustment off only")
    for name in ("MinimumImageSampleDistance", "MaximumImageSampleDistance"):
        check(decorators(proxy.GetProperty(name)) == [("AutoAdjustSampleDistances", "1")],
              "%s shown with auto-adjustment on only" % name)
    for name in ("GridBarsColor", "GridBarsWidth"):
        check(decorators(proxy.GetProperty(name)) == [("GridBars", "0")] and
              inverse_decorator(proxy.GetProperty(name)),
              "%s shown only with Grid Bars above 0 (GridBars 0, inverse)" % name)
    check(proxy.GetProperty("GridBarsColor").GetPanelWidget() == "color_selector",
          "Grid Bars Color has a colour chooser")
    for name in ("Method", "BlendMode", "OpacityModel", "Ordering", "CellScalarsToPoints",
                 "GridBars", "AutoAdjustSampleDistances"):
        check(decorators(proxy.GetProperty(name)) == [], "%s shown for both methods" % name)
    for name in ours:
        p = proxy.GetProperty(name)
        check(p is not None and p.GetPanelVisibility() in ("default", "advanced"),
              "%s has a widget in the panel (panel_visibility %s)"
              % (name, p.GetPanelVisibility() if p else None))
    # --- help: every property of the mapper's proxy has its Documentation
    # (the panel's tooltip, Python's help()), a sentence or more.
    mapper_proxy = proxy.GetProperty("Method").GetParent()
    it = mapper_proxy.NewPropertyIterator()
    it.Begin()
    documented = 0
    while not it.IsAtEnd():
        doc = it.GetProperty().GetDocumentation()
        text = " ".join((doc.GetDescription() or "").split()) if doc else ""
        check(len(text) >= 40 and text.endswith("."),
              "%s has a Documentation that reads as a sentence: %r" % (it.GetKey(), text[:60]))
        documented += 1
        it.Next()
    check(documented >= len(ours), "%d documented properties" % documented)

    # --- grid bars: off by default, reach the mapper, drawn -------------------
    mapper = mapper_of(display)
    check(display.GridBars == 0 and mapper.GetGridBars() == 0, "Grid Bars off by default")
    Render(view)
    screenshot(view, "ParaViewPTPanelNoBars")
    display.GridBars = 2
    display.GridBarsColor = [1.0, 0.0, 0.0]
    display.GridBarsWidth = 0.01
    Render(view)
    check(mapper.GetGridBars() == 2 and tuple(mapper.GetGridBarsColor()) == (1.0, 0.0, 0.0) and
          mapper.GetGridBarsWidth() == 0.01, "Grid Bars, their colour and width reach the mapper")
    screenshot(view, "ParaViewPTPanelGridBars")
    red_bars = red_pixels(os.path.join(args.tempdir, "ParaViewPTPanelGridBars.png"))
    red_plain = red_pixels(os.path.join(args.tempdir, "ParaViewPTPanelNoBars.png"))
    check(red_bars > 0.01 and red_plain == 0.0,
          "the red bars are drawn (%.1f%% of the pixels red; %.1f%% without bars)"
          % (100 * red_bars, 100 * red_plain))
    display.GridBars = 0
    Render(view)

    # --- entry texts, and numbers for them --------------------------------------
    for name, values in (("Method", ["Classic (1990)", "Exact"]),
                         ("IntegrationForm", ["Exponential", "Linear"]),
                         ("OpacityModel", ["VTK", "Linear Tau"]),
                         ("Ordering", ["Automatic", "Centroid", "MPVO",
                                       "Order Independent (A-buffer)"])):
        check(list(display.GetProperty(name).Available) == values, "%s offers %s" % (name, values))
    mapper = mapper_of(display)
    display.Method = 1
    check(mapper.GetMethod() == 1 and display.Method == "Exact", "Method = 1 still sets Exact")
    display.Method = "Classic (1990)"
    check(mapper.GetMethod() == 0, "Method = 'Classic (1990)' sets the classic method")
    check(display.ABufferMemoryBudget == 512 and mapper.GetABufferMemoryBudget() == 512,
          "A-buffer budget exposed, 512 MiB by default")
    display.ABufferMemoryBudget = 64
    Render(view)
    check(mapper.GetABufferMemoryBudget() == 64, "A-buffer budget reaches the mapper")

    # --- read-only properties after a render ----------------------------------
    display.Ordering = "Centroid"
    Render(view)
    display.UpdatePropertyInformation()
    tets = display.GetPropertyValue("NumberOfTetrahedra")
    check(tets == mapper.GetNumberOfTetrahedra() and tets > 0, "Tetrahedra: %s" % tets)
    check(display.GetPropertyValue("LastOrderingUsed") == "Centroid",
          "Last Ordering Used: %s" % display.GetPropertyValue("LastOrderingUsed"))
    check(display.GetPropertyValue("LastFrameFellBack") == 0, "Last Frame Fell Back: off")
    render_time = display.GetPropertyValue("LastRenderTime")
    check(render_time > 0 and abs(render_time - mapper.GetLastRenderTime()) < 1e-9,
          "Render Time: %.4f s" % render_time)
    for name in ("LastSortTime", "LastDecomposeTime", "LastDrawTime"):
        check(display.GetPropertyValue(name) >= 0, "%s: %.4f s" % (name, display.GetPropertyValue(name)))
    display.Ordering = "MPVO"
    Render(view)
    display.UpdatePropertyInformation()
    check(display.GetPropertyValue("LastOrderingUsed") == "MPVO", "after MPVO: Last Ordering Used MPVO")
    check(display.GetPropertyValue("LastNumberOfCellsInCycles") == 0,
          "the Wavelet's tetrahedra have no visibility cycles")
    # Automatic on a convex mesh: plain MPVO, no order check ran.
    display.Ordering = "Automatic"
    Render(view)
    display.UpdatePropertyInformation()
    verified = display.GetPropertyValue("LastOrderVerified")
    violations = display.GetPropertyValue("LastNumberOfOrderViolations")
    check(verified == int(mapper.GetLastOrderVerified()) and verified == 0 and
          violations == mapper.GetLastNumberOfOrderViolations() == 0,
          "Last Order Verified %s, Order Violations %s: as the mapper's, no check on a convex mesh"
          % (verified, violations))


LoadPlugin(args.plugin, remote=False, ns=globals())
if args.part == "celldata":
    cell_data()
else:
    panel()
finish()
