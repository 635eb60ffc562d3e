"""Parallel images equal to serial: the Projected Tetrahedra mode under
pvbatch on 1, 2 and 3 MPI ranks, on a real non-convex mesh (SPX).

    pvpython ParaViewPTParallel.py --plugin PLUGIN.so --pvbatch PVBATCH
        --mpiexec MPIEXEC [--mpi-flag F ...] --data DIR -T TEMPDIR

The driver (this script under pvpython) writes SPX as a .pvtu of 3 pieces
with one ghost level (vtkExtractUnstructuredGridPiece marks the copies
vtkGhostType DUPLICATECELL), then runs this script again as a renderer
(--render) under pvbatch on 1 rank and under mpiexec on 2 and 3 ranks,
and compares the PNGs. Each render reads the .pvtu, redistributes it with
ParaView's RedistributeDataSet, Boundary Mode "Split cells", and shows it
as Volume with Use Data Partitions on (README, "ParaView in parallel"):
every rank then holds the cells inside one box of ParaView's kd-tree,
split at its faces, and IceT composites the boxes in visibility order.

Checked (the serial reference is SPX's .vtk, shown as Volume as is):
  - serial: the .pvtu's 4883 ghost copies are not drawn (the mapper counts
    them, GetNumberOfGhostCells, and draws SPX's 12936 tetrahedra), and the
    image equals the one from the plain .vtk within 1/255 (same cells, in
    another order: float rounding only);
  - exact, 2 and 3 ranks: within 2/255 of serial everywhere at 2 ranks,
    4/255 at 3, mean under 0.1/255 (compositing_bound: IceT composites the
    ranks' 8-bit premultiplied images, each rank's image rounds once and
    each blend truncates once; ParaView 5.11 offers no float compositing
    of colour);
  - classic, 2 and 3 ranks: no further from the serial exact image than
    serial classic is, plus the same compositing bound. Classic approximates each
    tetrahedron (the 1990 paper's linear colour and opacity across each
    triangle); the cells split at the boxes' faces are other tetrahedra, so
    its image changes there by up to its own approximation error and no
    bound tighter than that error holds;
  - at two views: ParaView's default camera (looking down -Z: parallel to
    the kd-tree's cut planes, the view where overlapping pieces composite
    worst) and an oblique one.
The view is small (200x200) for CI's 2 cores.
"""
import argparse
import os
import subprocess
import sys

PT_MODE = "Projected Tetrahedra (Shirley-Tuchman)"
SIZE = [200, 200]
# SPX's scalars 0..2.254; unit distance 0.05 makes SPX nearly opaque in its
# thick parts, so a misordered rank shows (README, "ParaView in parallel").
RANGE = (0.0, 2.254)
UNIT_DISTANCE = 0.05
VIEWS = [("default", 0.0, 0.0), ("oblique", 35.0, 25.0)]
METHODS = [("exact", "Exact"), ("classic", "Classic (1990)")]
SPX_TETRAHEDRA = 12936
GHOST_COPIES = 4883  # vtkExtractUnstructuredGridPiece's ghost level 1 over 3 pieces of SPX

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("-T", dest="tempdir", required=True)
parser.add_argument("--data", default=os.environ.get("PT_DATA_DIR", ""))
parser.add_argument("--pvbatch")
parser.add_argument("--mpiexec")
parser.add_argument("--mpi-flag", action="append", default=[])
parser.add_argument("--compare-default", action="store_true",
                    help="also render ParaView's default distribution in parallel and print "
                         "its difference to serial (not checked)")
parser.add_argument("--render", help="renderer: the input file")
parser.add_argument("--tag")
parser.add_argument("--split", action="store_true",
                    help="renderer: RedistributeDataSet (Split cells) and Use Data Partitions")
args = parser.parse_args()


def render():
    """Under pvbatch (any number of ranks): the images of each method and view."""
    try:
        import projectedtetra  # noqa: F401 (the mapper's wrapped methods, for its counts)
    except ImportError:
        projectedtetra = None
    from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction,
                                 GetOpacityTransferFunction, LoadPlugin, OpenDataFile,
                                 RedistributeDataSet, Render, SaveScreenshot, Show)

    LoadPlugin(args.plugin, ns=globals())
    source = OpenDataFile(args.render)
    if args.split:
        source = RedistributeDataSet(Input=source)
        source.BoundaryMode = "Split cells"
    view = CreateView("RenderView")
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    view.UseFXAA = 0
    display = Show(source, view)
    display.SetRepresentationType("Volume")
    ColorBy(display, ("POINTS", "scalars"))
    if args.split:
        display.UseDataPartitions = 1
    display.SelectMapper = PT_MODE
    lut = GetColorTransferFunction("scalars")
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(*RANGE)
    pwf = GetOpacityTransferFunction("scalars")
    pwf.Points = [RANGE[0], 0.0, 0.5, 0.0, RANGE[1], 0.6, 0.5, 0.0]
    display.ScalarOpacityUnitDistance = UNIT_DISTANCE
    Render(view)
    mapper = display.SMProxy.GetProperty("Method").GetParent().GetClientSideObject()
    for method_tag, method in METHODS:
        display.Method = method
        for view_tag, azimuth, elevation in VIEWS:
            camera = view.GetActiveCamera()
            camera.SetFocalPoint(0.0, 0.0, 0.0)
            camera.SetPosition(0.0, 0.0, 1.0)
            camera.SetViewUp(0.0, 1.0, 0.0)
            camera.Azimuth(azimuth)
            camera.Elevation(elevation)
            camera.OrthogonalizeViewUp()
            view.ResetCamera()
            Render(view)
            SaveScreenshot(os.path.join(args.tempdir, "%s_%s_%s.png" % (args.tag, method_tag, view_tag)),
                           view, ImageResolution=SIZE, TransparentBackground=0)
    # This rank's mapper (rank 0's: pvbatch runs the script there).
    if projectedtetra is not None:
        print("COUNTS %d %d" % (mapper.GetNumberOfTetrahedra(), mapper.GetNumberOfGhostCells()),
              flush=True)


def compositing_bound(ranks):
    """The most, in 1/255, that IceT's 8-bit compositing can move a pixel from
    the serial 8-bit image: each of the `ranks` images rounds once (0.5),
    each of the ranks - 1 blends truncates once (ICET_OVER_UBYTE: < 1), the
    serial image rounds once (0.5). 2 at 2 ranks, 4 at 3."""
    return int(0.5 * ranks + (ranks - 1) + 0.5)


def read_rgb(path):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    if not os.path.exists(path):
        raise RuntimeError("no image %s: its render failed (see above)" % path)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[..., :3].astype(np.int32)


def drive():
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from ptparaviewtest import check, finish

    spx = os.path.join(args.data, "spx.vtk")
    if not os.path.exists(spx):
        print("SKIP: %s not found (set PT_DATA_DIR to the shared data folder)" % spx)
        sys.exit(125)  # ctest's SKIP_RETURN_CODE; the driver renders nothing itself
    os.makedirs(args.tempdir, exist_ok=True)

    # SPX as 3 pieces with one ghost level: a ghost-level reader's input.
    from vtkmodules.vtkFiltersParallel import vtkExtractUnstructuredGridPiece
    from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
    from vtkmodules.vtkIOParallelXML import vtkXMLPUnstructuredGridWriter

    reader = vtkUnstructuredGridReader()
    reader.SetFileName(spx)
    pieces = vtkExtractUnstructuredGridPiece()
    pieces.SetInputConnection(reader.GetOutputPort())
    pvtu = os.path.join(args.tempdir, "ParaViewPTParallel_spx.pvtu")
    writer = vtkXMLPUnstructuredGridWriter()
    writer.SetInputConnection(pieces.GetOutputPort())
    writer.SetFileName(pvtu)
    writer.SetNumberOfPieces(3)
    writer.SetStartPiece(0)
    writer.SetEndPiece(2)
    writer.SetGhostLevel(1)
    check(writer.Write() == 1, "SPX written as 3 pieces with one ghost level")

    script = os.path.abspath(__file__)
    common = ["--plugin", args.plugin, "-T", args.tempdir]

    def run(ranks, tag, source, split):
        command = [args.pvbatch, script] + common + ["--render", source, "--tag", tag]
        if split:
            command.append("--split")
        if ranks > 1:
            command = [args.mpiexec] + args.mpi_flag + ["-n", str(ranks)] + command
        # pvpython has initialized MPI itself (Open MPI's singleton): its
        # OMPI_/PMIX_ variables would make the child mpiexec fail.
        env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
        result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                universal_newlines=True, timeout=400, env=env)
        output = result.stdout
        bad = [l for l in output.splitlines() if "ERR|" in l or "WARN|" in l or "Traceback" in l]
        check(result.returncode == 0 and not bad, "%s: pvbatch on %d rank(s) ran cleanly%s"
              % (tag, ranks, "" if not bad else ": " + " / ".join(bad[:3])))
        if result.returncode != 0 or bad:
            print(output[-3000:])
        counts = [l.split()[1:] for l in output.splitlines() if l.startswith("COUNTS")]
        return [int(c) for c in counts[0]] if counts else None

    plain = run(1, "serial", spx, False)
    counts = run(1, "serial_pvtu", pvtu, False)
    if check(counts is not None, "the mapper's counts are readable (projectedtetra importable)"):
        # ParaView's Volume representation may drop the copies before the
        # mapper sees them (its tetrahedra-only preprocessing); else the
        # mapper does (GetNumberOfGhostCells). Either way SPX's cells, once.
        check(counts[0] == SPX_TETRAHEDRA and counts[1] in (0, GHOST_COPIES),
              "serial .pvtu: %d tetrahedra drawn (expected %d), %d ghost copies left out by the mapper"
              % (counts[0], SPX_TETRAHEDRA, counts[1]))
        check(plain == [SPX_TETRAHEDRA, 0], "serial .vtk: %s tetrahedra drawn, no ghosts" % plain)
    for ranks in (2, 3):
        run(ranks, "ranks%d" % ranks, spx, True)
        if args.compare_default:
            run(ranks, "default%d" % ranks, spx, False)

    def image(tag, method, view):
        return read_rgb(os.path.join(args.tempdir, "%s_%s_%s.png" % (tag, method, view)))

    for view_tag, _, _ in VIEWS:
        for method_tag, _ in METHODS:
            serial = image("serial", method_tag, view_tag)
            ghosts = image("serial_pvtu", method_tag, view_tag)
            d = abs(serial - ghosts).max()
            check(d <= 1, "%s %s: .pvtu with ghost cells = plain .vtk, max difference %d/255 <= 1"
                  % (method_tag, view_tag, d))
        serial_exact = image("serial", "exact", view_tag)
        serial_classic = image("serial", "classic", view_tag)
        classic_error = abs(serial_classic - serial_exact)
        for ranks in (2, 3):
            tag = "ranks%d" % ranks
            exact = image(tag, "exact", view_tag)
            d = abs(exact - serial_exact)
            bound = compositing_bound(ranks)
            check(d.max() <= bound and d.mean() <= 0.1,
                  "exact, %s view, %d ranks: max difference to serial %d/255 <= %d, mean %.3f <= 0.1 "
                  "(%d pixels over 2/255)" % (view_tag, ranks, d.max(), bound, d.mean(),
                                             (d.max(axis=2) > 2).sum()))
            classic = image(tag, "classic", view_tag)
            e = abs(classic - serial_exact)
            print("      classic, %s view, %d ranks: to serial classic max %d/255; to serial exact "
                  "max %d mean %.3f, serial classic's own max %d mean %.3f"
                  % (view_tag, ranks, abs(classic - serial_classic).max(), e.max(), e.mean(),
                     classic_error.max(), classic_error.mean()))
            if args.compare_default:
                for method_tag, _ in METHODS:
                    d = abs(image("default%d" % ranks, method_tag, view_tag)
                            - image("serial", method_tag, view_tag))
                    print("      ParaView's default distribution (no split), %s, %s view, %d ranks: "
                          "max difference to serial %d/255, mean %.3f, %d pixels over 2/255"
                          % (method_tag, view_tag, ranks, d.max(), d.mean(), (d.max(axis=2) > 2).sum()))
            check(e.max() <= classic_error.max() + bound and e.mean() <= classic_error.mean() + 0.1,
                  "classic, %s view, %d ranks: error to serial exact (max %d, mean %.3f) within "
                  "serial classic's (max %d, mean %.3f) + the compositing bound, + 0.1/255 mean"
                  % (view_tag, ranks, e.max(), e.mean(), classic_error.max(), classic_error.mean()))
    finish()


if args.render:
    render()
else:
    drive()
