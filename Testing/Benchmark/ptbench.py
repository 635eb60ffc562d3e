#!/usr/bin/python3
"""ptbench: speed against accuracy for the Projected Tetrahedra mapper and VTK's.

Renders every scene (the built-in scene, real meshes from ../shared/data,
generated binary stars from 10 thousand to 5 million tetrahedra) with every
method -- ours (vtkPTVolumeMapper classic / exact, with the centroid order,
vtkPTMPVOSort and the order-independent A-buffer) and VTK's
(vtkOpenGLProjectedTetrahedraMapper, vtkUnstructuredGridVolumeZSweepMapper,
vtkUnstructuredGridVolumeRayCastMapper with its default and its linear
integrator, vtkResampleToImage 128^3 + vtkSmartVolumeMapper) -- at one image
size, every method of a scene and view in turn on the same window of one
worker process, and measures
  * the first frame with its setup (SetInputData to the end of the first Render),
  * the median, min/max and quartiles of the orbit frames (Azimuth 1 degree per
    frame, so every frame re-sorts), split by stage for our mapper
    (SynchronizeTiming on),
  * the peak memory of the method (VmHWM of a short worker process of its own,
    reset through /proc/self/clear_refs once the mesh is loaded; the same figure
    from the shared worker is kept beside it),
  * the error of the first frame against the exact image of
    vtkPTReferenceRenderer at the same size and camera: RMSE, PSNR (peak 1 on
    8-bit RGB / 255 composited over the background), largest per-pixel error.

Writes results.csv, results.json, summary.md, charts (PNG) and the scene files
(scenes/<scene>/<view>/tf.json, camera.json, scene.json) into --output-dir.
Caches (prepared meshes as .vtu, reference images and method images as .npy)
go to --cache-dir, never into the repository.

Modes: quick (default, about 8.5 minutes on 2 cores), --full (hours), --tiny (the ctest
smoke test: one small scene, 2 methods, 3 frames, 64x64). --separate-processes runs
every scene, view and method in a worker and window of its own instead (the old design).
A worker that dies (VTK's ZSweep aborts on some inputs) or runs past a method's timeout
costs only that method: the rest go on in a new worker.

Run (the build's Python package on PYTHONPATH, under Xvfb):
  PYTHONPATH=build-bench/lib/python3/site-packages \\
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \\
  /usr/bin/python3 Testing/Benchmark/ptbench.py [--full] [--output-dir DIR]

Without a DISPLAY the script re-runs itself under xvfb-run when it can.
The target ratios (exact and classic against vtkOpenGLProjectedTetrahedraMapper)
come from pairs interleaved frame by frame on one window; see README.md.
"""
import argparse
import csv
import hashlib
import json
import math
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
XVFB = ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24 -noreset"]

# ---------------------------------------------------------------------------
# Methods

# name -> description. family: ours / vtk. model: opacity model it is compared under.
METHODS = {
    "classic-centroid": dict(family="ours", method="classic", order="centroid",
                             label="classic, centroid order"),
    "classic-mpvo": dict(family="ours", method="classic", order="mpvo",
                         label="classic, MPVO order"),
    "classic-abuffer": dict(family="ours", method="classic", order="abuffer",
                            label="classic, A-buffer"),
    "classic-auto": dict(family="ours", method="classic", order="auto",
                         label="classic, automatic ordering (the default)"),
    "exact-centroid": dict(family="ours", method="exact", order="centroid",
                           label="exact, centroid order"),
    "exact-mpvo": dict(family="ours", method="exact", order="mpvo",
                       label="exact, MPVO order"),
    "exact-abuffer": dict(family="ours", method="exact", order="abuffer",
                          label="exact, A-buffer"),
    "exact-auto": dict(family="ours", method="exact", order="auto",
                       label="exact, automatic ordering (the default)"),
    "vtk-pt": dict(family="vtk", label="vtkOpenGLProjectedTetrahedraMapper"),
    "vtk-zsweep": dict(family="vtk", label="vtkUnstructuredGridVolumeZSweepMapper"),
    "vtk-bunyk": dict(family="vtk", label="vtkUnstructuredGridVolumeRayCastMapper (default integrator)"),
    "vtk-bunyk-linear": dict(family="vtk",
                             label="vtkUnstructuredGridVolumeRayCastMapper + LinearRayIntegrator"),
    "vtk-resample128": dict(family="vtk", label="vtkResampleToImage 128^3 + vtkSmartVolumeMapper"),
}
# VTK's unstructured mappers compute the linear-tau model (scene-format.md);
# the image-data ray caster behind vtkSmartVolumeMapper computes VTK's model.
def compared_model(method):
    return "vtk" if method == "vtk-resample128" else "linear-tau"


STYLE = {  # colour, marker
    "classic-centroid": ("#1f77b4", "o"), "classic-mpvo": ("#4fa3e0", "o"),
    "classic-abuffer": ("#0b3d6b", "o"), "classic-auto": ("#9ecae1", "h"),
    "exact-centroid": ("#2ca02c", "s"), "exact-mpvo": ("#7fd17f", "s"),
    "exact-abuffer": ("#145214", "s"), "exact-auto": ("#c7e9c0", "H"),
    "vtk-pt": ("#d62728", "^"), "vtk-zsweep": ("#ff7f0e", "v"),
    "vtk-bunyk": ("#9467bd", "D"), "vtk-bunyk-linear": ("#c5b0d5", "D"),
    "vtk-resample128": ("#7f7f7f", "P"),
}

# ---------------------------------------------------------------------------
# Scenes

# Real meshes of ../shared/data: name -> (file, point array, note)
REAL = [
    ("bluntfin", "bluntfin_tets_merged.vtu", "Density", "CFD, 6 tets/hex, convex"),
    ("comb", "comb_tets_merged.vtu", "Density", "CFD combustor, 6 tets/hex"),
    ("spx", "spx.vtk", "scalars", "classic PT test mesh, non-convex"),
    ("fertility", "fertility_ftetwild.vtu", "heat", "genus 4, fTetWild"),
    ("casting", "casting_tetgen.vtu", "heat", "TetGen"),
    ("screw", "screw_gmsh.vtu", "wave", "gmsh, non-convex"),
    ("impeller", "impeller_stresstest_out.vtu", "dist", "hexahedra -> vtkPTTetrahedralize"),
    ("torus", "torus.vtk", "scalars", "genus 1, 30 zero-volume tets"),
    ("hexa", "hexa.vtk", "scalars", "hexahedra -> vtkPTTetrahedralize"),
]
VIEWS = ["persp-low", "persp-high", "par-high", "inside"]

# Binary star grids (nodes) for the scaling series: 5 tets per cell.
def star_dims(target):
    best = None
    for a in range(4, 400):
        c = max(1, round(a * 14 / 32))
        n = 5 * a * a * c
        if best is None or abs(n - target) < abs(best[1] - target):
            best = ((a + 1, a + 1, c + 1), n)
    return best


# Every orbit has at least this many frames (fewer only where fewer are asked
# for, as in --tiny); the time cap (max_orbit_s) cuts it only after them.
MIN_ORBIT_FRAMES = 10


def mode_config(args):
    """What each mode runs: (scene, views) list, methods, scaling sizes, size, frames."""
    all_methods = list(METHODS)
    if args.tiny:
        cfg = dict(scenes=[("star-10k", ["paper"])], methods=["classic-centroid", "vtk-pt"],
                   scaling=[], scaling_methods=[], size=64, frames=3, max_orbit_s=10,
                   hardest=1, timeout=300)
    elif args.full:
        scenes = [("builtin", ["paper"] + VIEWS)] + [(r[0], list(VIEWS)) for r in REAL]
        cfg = dict(scenes=scenes, methods=all_methods,
                   scaling=[10_000, 100_000, 500_000, 1_000_000, 5_000_000],
                   scaling_methods=["classic-centroid", "classic-mpvo", "exact-centroid",
                                    "exact-abuffer", "vtk-pt", "vtk-bunyk", "vtk-zsweep"],
                   size=512, frames=20, max_orbit_s=120, hardest=4, timeout=1800,
                   view_timeout={("vtk-zsweep", "inside"): 120},
                   max_tets={"vtk-zsweep": 300_000})
    else:
        scenes = [("builtin", ["paper", "par-high", "inside"]), ("spx", ["persp-high"]),
                  ("bluntfin", ["persp-low"])]
        cfg = dict(scenes=scenes, methods=[m for m in all_methods if not m.endswith("-auto")],
                   scaling=[10_000, 100_000, 500_000, 1_000_000],
                   scaling_methods=["classic-centroid", "exact-centroid", "vtk-pt"],
                   size=256, frames=10, max_orbit_s=8, hardest=2, timeout=180,
                   max_tets={"vtk-zsweep": 20_000}, skip_views={("vtk-zsweep", "inside")},
                   view_timeout={("vtk-zsweep", "inside"): 120},
                   paired_frames=20, paired_max_s=30)
    cfg["no_skip"] = args.no_skip
    cfg["memory_processes"] = not args.no_memory_processes
    if args.timeout:
        cfg["timeout"] = args.timeout
        cfg["view_timeout"] = {k: args.timeout for k in cfg.get("view_timeout", {})}
    if args.size:
        cfg["size"] = args.size
    if args.frames:
        cfg["frames"] = args.frames
    if args.max_orbit_seconds is not None:
        cfg["max_orbit_s"] = args.max_orbit_seconds
    if args.methods:
        cfg["methods"] = [m for m in args.methods.split(",") if m]
        cfg["scaling_methods"] = [m for m in cfg["scaling_methods"] if m in cfg["methods"]]
    if args.scenes:
        wanted = args.scenes.split(",")
        known = dict(cfg["scenes"])
        out = []
        for w in wanted:
            name, _, views = w.partition(":")
            default = ["paper"] if name == "builtin" or name.startswith("star") else ["persp-low"]
            views = views.split("+") if views else known.get(name, default)
            out.append((name, views))
        cfg["scenes"] = out
    if args.no_scaling:
        cfg["scaling"] = []
    if args.scaling:
        cfg["scaling"] = [int(float(s)) for s in args.scaling.split(",") if s]
    for m in cfg["methods"]:
        if m not in METHODS:
            sys.exit("ptbench: unknown method '%s' (known: %s)" % (m, ", ".join(METHODS)))
    return cfg


# ---------------------------------------------------------------------------
# Small helpers

def log(msg):
    print(msg, flush=True)


def proc_status(key):
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith(key + ":"):
                    return int(line.split()[1]) / 1024.0  # MiB
    except OSError:
        pass
    return float("nan")


def reset_peak_rss():
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


def percentile(values, q):
    import numpy as np
    return float(np.percentile(values, q)) if len(values) else float("nan")


def clean(value):
    """JSON-safe: NaN/inf -> None."""
    if isinstance(value, float) and (math.isnan(value) or math.isinf(value)):
        return None
    if isinstance(value, dict):
        return {k: clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [clean(v) for v in value]
    return value


def sha(*parts):
    h = hashlib.sha1()
    for p in parts:
        h.update(json.dumps(p, sort_keys=True).encode() if not isinstance(p, bytes) else p)
    return h.hexdigest()[:16]


def setup_vtk():
    """STDThread SMP backend (Debian's VTK defaults to Sequential); returns (backend, threads)."""
    from vtkmodules.vtkCommonCore import vtkSMPTools, vtkStringOutputWindow, vtkOutputWindow
    vtkSMPTools.SetBackend("STDThread")
    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    return vtkSMPTools.GetBackend(), vtkSMPTools.GetEstimatedNumberOfThreads(), window


# ---------------------------------------------------------------------------
# Scene files (scene-format.md)

def tf_from_property(prop, background, model=None):
    color = prop.GetRGBTransferFunction(0)
    opacity = prop.GetScalarOpacity(0)
    tf = {"color": [], "opacity": [], "unit_distance": prop.GetScalarOpacityUnitDistance(0),
          "background": list(background)}
    node = [0.0] * 6
    for i in range(color.GetSize()):
        color.GetNodeValue(i, node)
        tf["color"].append([node[0], node[1], node[2], node[3]])
    node = [0.0] * 4
    for i in range(opacity.GetSize()):
        opacity.GetNodeValue(i, node)
        tf["opacity"].append([node[0], node[1]])
    if model:
        tf["opacity_model"] = model
    return tf


def make_property(tf):
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
    color = vtkColorTransferFunction()
    color.SetColorSpaceToRGB()
    color.ClampingOn()
    for s, r, g, b in tf["color"]:
        color.AddRGBPoint(s, r, g, b)
    opacity = vtkPiecewiseFunction()
    opacity.ClampingOn()
    for s, a in tf["opacity"]:
        opacity.AddPoint(s, a)
    prop = vtkVolumeProperty()
    prop.SetColor(0, color)
    prop.SetScalarOpacity(0, opacity)
    prop.SetScalarOpacityUnitDistance(0, tf["unit_distance"])
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    return prop


def camera_to_dict(cam):
    return {"position": list(cam.GetPosition()), "focal_point": list(cam.GetFocalPoint()),
            "view_up": list(cam.GetViewUp()), "view_angle": cam.GetViewAngle(),
            "parallel_projection": bool(cam.GetParallelProjection()),
            "parallel_scale": cam.GetParallelScale(),
            "clipping_range": list(cam.GetClippingRange())}


def apply_camera(d, cam):
    cam.SetPosition(d["position"])
    cam.SetFocalPoint(d["focal_point"])
    cam.SetViewUp(d["view_up"])
    cam.SetViewAngle(d.get("view_angle", 30.0))
    cam.SetParallelProjection(1 if d.get("parallel_projection") else 0)
    cam.SetParallelScale(d.get("parallel_scale", 1.0))
    if "clipping_range" in d:
        cam.SetClippingRange(d["clipping_range"])


def dump_key_per_line(doc):
    lines = ["  %s: %s" % (json.dumps(k), json.dumps(v)) for k, v in doc.items()]
    return "{\n" + ",\n".join(lines) + "\n}\n"


def generic_tf(lo, hi, diag, kind):
    r = (hi - lo) or 1.0
    color = [[lo, 0.05, 0.08, 0.35], [lo + 0.25 * r, 0.15, 0.55, 0.95],
             [lo + 0.5 * r, 1.0, 0.55, 0.05], [lo + 0.75 * r, 0.9, 0.12, 0.1],
             [hi, 1.0, 1.0, 1.0]]
    if kind == "low":
        opacity = [[lo, 0.0], [lo + 0.05 * r, 0.0], [hi, 0.3]]
        unit = diag / 10.0
    else:  # high: two sharp bands, the second nearly opaque
        opacity = [[lo, 0.0], [lo + 0.1 * r, 0.0], [lo + 0.3 * r, 0.7], [lo + 0.45 * r, 0.05],
                   [lo + 0.6 * r, 0.05], [lo + 0.8 * r, 0.95], [hi, 0.95]]
        unit = diag / 40.0
    return {"color": [[float(x) for x in p] for p in color],
            "opacity": [[float(x) for x in p] for p in opacity],
            # 8-bit exact (26, 26, 31)/255: a background between two 8-bit values is rounded in
            # the window before the volume is composited over it, a bias of half a step.
            "unit_distance": float(unit), "background": [26 / 255, 26 / 255, 31 / 255],
            "opacity_model": "linear-tau"}


def merge_nodes(tf):
    """The same piecewise-linear transfer function with colour and opacity on one set of nodes.

    VTK 9.2's unstructured ray integrators (vtkUnstructuredGridPartialPreIntegration and
    vtkUnstructuredGridLinearRayIntegrator, behind vtkUnstructuredGridVolumeRayCastMapper and
    vtkUnstructuredGridVolumeZSweepMapper) read the scalar opacity only at the colour
    function's nodes: an opacity node between two colour nodes is lost (a band of opacity 0.9
    between colour nodes at 0 and 1 renders as nothing). Adding each function's nodes to the
    other, at the values it already has there, changes no function and lets those mappers see
    the transfer function every other method sees. --separate-nodes keeps the nodes apart.
    """
    import numpy as np
    c = np.array(tf["color"], dtype=float)
    o = np.array(tf["opacity"], dtype=float)
    nodes = np.unique(np.concatenate([c[:, 0], o[:, 0]]))
    out = dict(tf)
    out["color"] = [[float(x)] + [float(np.interp(x, c[:, 0], c[:, k])) for k in (1, 2, 3)]
                    for x in nodes]
    out["opacity"] = [[float(x), float(np.interp(x, o[:, 0], o[:, 1]))] for x in nodes]
    return out


def make_cameras(mesh, views):
    """camera dicts for the generic views of a mesh."""
    import numpy as np
    from vtkmodules.vtkRenderingCore import vtkCamera
    b = mesh.GetBounds()
    c = np.array([(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2])
    ext = np.array([b[1] - b[0], b[3] - b[2], b[5] - b[4]])
    radius = 0.5 * float(np.linalg.norm(ext)) or 1.0
    out = {}
    for view in views:
        cam = vtkCamera()
        if view in ("persp-low", "persp-high", "par-high"):
            parallel = view == "par-high"
            angle = 30.0
            dist = radius / math.sin(math.radians(angle / 2)) if not parallel else 3 * radius
            cam.SetFocalPoint(*c)
            cam.SetPosition(*(c + [0, 0, dist]))
            cam.SetViewUp(0, 1, 0)
            if parallel:
                cam.Azimuth(-50)
                cam.Elevation(35)
            else:
                cam.Azimuth(30)
                cam.Elevation(20)
            cam.OrthogonalizeViewUp()
            cam.SetViewAngle(angle)
            cam.SetParallelProjection(1 if parallel else 0)
            cam.SetParallelScale(radius)
            # Rotation invariant: the bounding sphere, so the orbit never clips.
            cam.SetClippingRange(max(1e-3 * dist, dist - 1.05 * radius), dist + 1.05 * radius)
        elif view == "inside":
            eye = inside_point(mesh, c)
            axis = int(np.argmax(ext))
            direction = np.zeros(3)
            direction[axis] = 1.0
            focal = eye + direction * 0.3 * 2 * radius
            up = np.zeros(3)
            up[(axis + 2) % 3] = 1.0
            cam.SetPosition(*eye)
            cam.SetFocalPoint(*focal)
            cam.SetViewUp(*up)
            cam.SetViewAngle(60.0)
            cam.SetParallelProjection(0)
            cam.SetClippingRange(1e-3 * radius, 3 * radius)
        else:
            raise ValueError(view)
        out[view] = camera_to_dict(cam)
    return out


def inside_point(mesh, center):
    """The bounds' centre if it lies in a cell, else the centroid of the cell nearest to it."""
    import numpy as np
    from vtkmodules.vtkCommonDataModel import vtkStaticCellLocator
    from vtkmodules.vtkFiltersCore import vtkCellCenters
    from vtkmodules.util.numpy_support import vtk_to_numpy
    b = mesh.GetBounds()
    # Off the bounds' centre by a little, so that the eye is on no vertex or face of a grid.
    center = np.array(center) + 0.0137 * np.array([b[1] - b[0], b[3] - b[2], b[5] - b[4]])
    loc = vtkStaticCellLocator()
    loc.SetDataSet(mesh)
    loc.BuildLocator()
    if loc.FindCell(list(center)) >= 0:
        return center
    cc = vtkCellCenters()
    cc.SetInputData(mesh)
    cc.Update()
    pts = vtk_to_numpy(cc.GetOutput().GetPoints().GetData())
    return pts[int(np.argmin(((pts - center) ** 2).sum(axis=1)))].astype(float)


# ---------------------------------------------------------------------------
# Preparing meshes (driver side)

def read_dataset(path):
    ext = os.path.splitext(path)[1].lower()
    if ext == ".vtk":
        from vtkmodules.vtkIOLegacy import vtkGenericDataObjectReader
        r = vtkGenericDataObjectReader()
    else:
        from vtkmodules.vtkIOXML import vtkXMLGenericDataObjectReader
        r = vtkXMLGenericDataObjectReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def single_scalar_mesh(tets, array):
    """The tetrahedra with one active float point array named 'scalar'."""
    from vtkmodules.vtkCommonCore import vtkFloatArray
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
    src = tets.GetPointData().GetArray(array) if array else tets.GetPointData().GetScalars()
    if src is None:
        raise RuntimeError("no point array '%s'" % array)
    scal = vtkFloatArray()
    scal.SetName("scalar")
    scal.SetNumberOfTuples(src.GetNumberOfTuples())
    scal.CopyComponent(0, src, 0)
    out = vtkUnstructuredGrid()
    out.SetPoints(tets.GetPoints())
    out.SetCells(tets.GetCellTypesArray(), tets.GetCells())
    out.GetPointData().SetScalars(scal)
    return out


def write_vtu(mesh, path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(path + ".part")
    w.SetInputData(mesh)
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    w.SetCompressorTypeToNone()
    if not w.Write():
        raise RuntimeError("cannot write " + path)
    os.replace(path + ".part", path)


def read_vtu(path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    mesh = r.GetOutput()
    mesh.GetPointData().SetActiveScalars("scalar")
    return mesh


def prepare_scene(name, views, data_dir, cache, merge=True):
    """-> dict(name, mesh_path, tets, source, views={view: {tf, camera}}) or None (skipped)."""
    import projectedtetra as pt
    from vtkmodules.vtkRenderingCore import vtkCamera, vtkVolumeProperty
    if name == "builtin" or name.startswith("star-"):
        if name == "builtin":
            dims, source = (33, 33, 15), "built-in scene (vtkPTBuiltInScene::NewMesh)"
        else:
            target = int(float(name[5:].replace("k", "e3").replace("M", "e6")))
            dims = star_dims(target)[0]
            source = "vtkPTBinaryStarSource Dimensions %s -> vtkPTTetrahedralize" % (dims,)
        key = "star-%dx%dx%d" % dims
        path = os.path.join(cache, key + ".vtu")
        if not os.path.exists(path):
            if name == "builtin":
                tets = pt.vtkPTBuiltInScene.NewMesh()
            else:
                s = pt.vtkPTBinaryStarSource()
                s.SetDimensions(*dims)
                t = pt.vtkPTTetrahedralize()
                t.SetInputConnection(s.GetOutputPort())
                t.Update()
                tets = t.GetOutput()
            write_vtu(single_scalar_mesh(tets, "density"), path)
        array, file = "density", None
    else:
        entry = [r for r in REAL if r[0] == name]
        if not entry:
            raise SystemExit("ptbench: unknown scene '%s'" % name)
        _, file, array, note = entry[0]
        src = os.path.join(data_dir, file) if data_dir else ""
        if not data_dir or not os.path.exists(src):
            return None
        source = "%s (%s) -> vtkPTTetrahedralize, point array '%s'" % (src, note, array)
        st = os.stat(src)
        path = os.path.join(cache, "%s-%s.vtu" % (name, sha(src, st.st_size, st.st_mtime, array)))
        if not os.path.exists(path):
            data = read_dataset(src)
            t = pt.vtkPTTetrahedralize()
            t.SetInputData(data)
            t.Update()
            write_vtu(single_scalar_mesh(t.GetOutput(), array), path)
    mesh = read_vtu(path)
    lo, hi = mesh.GetPointData().GetScalars().GetRange()
    b = mesh.GetBounds()
    diag = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
    scene = dict(name=name, mesh_path=path, tets=mesh.GetNumberOfCells(),
                 points=mesh.GetNumberOfPoints(), source=source, data_file=file,
                 array=array, range=[lo, hi], views={})
    generic = [v for v in views if v != "paper"]
    cams = make_cameras(mesh, generic)
    for view in views:
        if view == "paper":
            prop = vtkVolumeProperty()
            pt.vtkPTBuiltInScene.ConfigureProperty(prop)
            bg = [0.0, 0.0, 0.0]
            pt.vtkPTBuiltInScene.GetBackground(bg)
            tf = tf_from_property(prop, bg, "linear-tau")
            cam = vtkCamera()
            pt.vtkPTBuiltInScene.ConfigureCamera(cam, mesh.GetBounds(), False)
            camera = camera_to_dict(cam)
        else:
            tf = generic_tf(lo, hi, diag, "low" if view in ("persp-low", "inside") else "high")
            camera = cams[view]
        if merge:
            tf = merge_nodes(tf)
        scene["views"][view] = dict(tf=tf, camera=camera)
    return scene


def write_scene_files(scene, out_dir, size):
    for view, v in scene["views"].items():
        d = os.path.join(out_dir, "scenes", scene["name"], view)
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, "tf.json"), "w") as f:
            f.write(dump_key_per_line(v["tf"]))
        with open(os.path.join(d, "camera.json"), "w") as f:
            f.write(dump_key_per_line(v["camera"]))
        info = {"scene": scene["name"], "view": view, "tetrahedra": scene["tets"],
                "source": scene["source"], "data_file": scene["data_file"],
                "point_array": scene["array"], "size": [size, size],
                "ptrender": ptrender_command(scene, view, size)}
        with open(os.path.join(d, "scene.json"), "w") as f:
            f.write(dump_key_per_line(info))


def ptrender_command(scene, view, size):
    d = "Testing/Benchmark/results/scenes/%s/%s" % (scene["name"], view)
    if scene["data_file"]:
        inp = "--input ../shared/data/%s --scalar %s " % (scene["data_file"], scene["array"])
    elif scene["name"] == "builtin":
        inp = ""
    else:
        inp = "--input <cache>/%s " % os.path.basename(scene["mesh_path"])
    return ("build-bench/bin/ptrender %s--tf %s/tf.json --camera %s/camera.json --size %d %d "
            "--method exact --output out.png" % (inp, d, d, size, size))


# ---------------------------------------------------------------------------
# Reference images (driver side)

def reference_image(scene, view, model, size, cache):
    """uint8 H x W x 3, row 0 at the top, cached as .npy; and the render time (0 if cached)."""
    import numpy as np
    v = scene["views"][view]
    import projectedtetra  # noqa: F401  (maps the libraries; a rebuilt reference is a new key)
    with open("/proc/self/maps") as f:
        lib = sorted({l.split()[-1] for l in f if "libvtkPTRendering" in l})
    build = [(p, os.path.getsize(p), os.path.getmtime(p)) for p in lib if os.path.exists(p)]
    key = sha("ref", os.path.basename(scene["mesh_path"]), scene["tets"], v["tf"], v["camera"],
              model, size, build)
    path = os.path.join(cache, "ref-%s-%s-%s-%s.npy" % (scene["name"], view, model, key))
    if os.path.exists(path):
        return np.load(path), 0.0
    import projectedtetra as pt
    from vtkmodules.vtkRenderingCore import vtkCamera
    from vtkmodules.util.numpy_support import vtk_to_numpy
    mesh = read_vtu(scene["mesh_path"])
    ref = pt.vtkPTReferenceRenderer()
    ref.SetInputData(mesh)
    ref.SetVolumeProperty(make_property(v["tf"]))
    ref.SetOpacityModel(1 if model == "linear-tau" else 0)
    cam = vtkCamera()
    apply_camera(v["camera"], cam)
    ref.SetCamera(cam)
    ref.SetSize(size, size)
    ref.SetBackground(v["tf"]["background"])
    t = time.perf_counter()
    if not ref.Render():
        raise RuntimeError("reference failed for %s/%s" % (scene["name"], view))
    elapsed = time.perf_counter() - t
    rgba = vtk_to_numpy(ref.GetImage()).reshape(size, size, 4)
    img = np.round(np.clip(rgba[..., :3], 0.0, 1.0) * 255.0).astype(np.uint8)
    np.save(path, img)
    return img, elapsed


def image_errors(img, ref):
    """RMSE, PSNR (peak 1), largest per-pixel error (max over channels), share of pixels off by > 4/255."""
    import numpy as np
    a = img.astype(np.float64) / 255.0
    b = ref.astype(np.float64) / 255.0
    d = a - b
    rmse = float(np.sqrt(np.mean(d * d)))
    psnr = 99.0 if rmse == 0 else min(99.0, 20.0 * math.log10(1.0 / rmse))
    per_pixel = np.abs(d).max(axis=2)
    return rmse, psnr, float(per_pixel.max()), float((per_pixel > 4.0 / 255.0).mean())


# ---------------------------------------------------------------------------
# Worker: one scene and view, every method in turn on one window (or one method: --separate-processes)

def make_mapper(method, mesh, info):
    """The mapper with its input set (timed as setup by the caller)."""
    import projectedtetra as pt
    m = METHODS[method]
    if m["family"] == "ours":
        mapper = pt.vtkPTVolumeMapper()
        mapper.SetMethod(1 if m["method"] == "exact" else 0)
        mapper.SetOpacityModel(1)  # linear-tau for the timed run
        mapper.SynchronizeTimingOn()
        if hasattr(mapper, "SetOrdering"):  # the mapper's own orderings
            mapper.SetOrdering({"auto": 0, "centroid": 1, "mpvo": 2, "abuffer": 3}[m["order"]])
        elif m["order"] == "auto":
            raise NotImplementedError("this build's mapper has no automatic ordering")
        elif m["order"] == "mpvo":  # older builds: the sort set by hand
            if not hasattr(pt, "vtkPTMPVOSort"):
                raise NotImplementedError("vtkPTMPVOSort is not in this build")
            mapper.SetVisibilitySort(pt.vtkPTMPVOSort())
        elif m["order"] == "abuffer":
            mapper.OrderIndependentOn()
        else:
            mapper.SetVisibilitySort(pt.vtkPTCellCentroidSort())
        mapper.SetInputData(mesh)
        return mapper
    if method == "vtk-pt":
        from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLProjectedTetrahedraMapper
        mapper = vtkOpenGLProjectedTetrahedraMapper()
    elif method == "vtk-zsweep":
        from vtkmodules.vtkRenderingVolume import vtkUnstructuredGridVolumeZSweepMapper
        mapper = vtkUnstructuredGridVolumeZSweepMapper()
        mapper.AutoAdjustSampleDistancesOff()
        mapper.SetImageSampleDistance(1.0)
    elif method in ("vtk-bunyk", "vtk-bunyk-linear"):
        from vtkmodules.vtkRenderingVolume import (vtkUnstructuredGridLinearRayIntegrator,
                                                   vtkUnstructuredGridVolumeRayCastMapper)
        mapper = vtkUnstructuredGridVolumeRayCastMapper()
        mapper.AutoAdjustSampleDistancesOff()
        mapper.SetImageSampleDistance(1.0)
        if method == "vtk-bunyk-linear":
            mapper.SetRayIntegrator(vtkUnstructuredGridLinearRayIntegrator())
    elif method == "vtk-resample128":
        from vtkmodules.vtkFiltersCore import vtkResampleToImage
        from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkSmartVolumeMapper
        t = time.perf_counter()
        resample = vtkResampleToImage()
        resample.SetInputDataObject(mesh)
        resample.UseInputBoundsOn()
        resample.SetSamplingDimensions(128, 128, 128)
        resample.Update()
        image = resample.GetOutput()
        image.GetPointData().SetActiveScalars("scalar")
        info["resample_s"] = time.perf_counter() - t
        mapper = vtkSmartVolumeMapper()
        mapper.SetInputData(image)
        return mapper
    else:
        raise ValueError(method)
    mapper.SetInputData(mesh)
    return mapper


def grab(window, size):
    import numpy as np
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    from vtkmodules.util.numpy_support import vtk_to_numpy
    g = vtkWindowToImageFilter()
    g.SetInput(window)
    g.ReadFrontBufferOff()
    g.ShouldRerenderOff()
    g.SetInputBufferTypeToRGB()
    g.Update()
    img = vtk_to_numpy(g.GetOutput().GetPointData().GetScalars()).reshape(size, size, 3)
    return np.ascontiguousarray(img[::-1])  # OpenGL rows are bottom first


def worker_prelude():
    """Dies with the driver, STDThread SMP, every module a method needs imported (not timed)."""
    try:  # die with the driver
        import ctypes
        import signal
        ctypes.CDLL("libc.so.6").prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    backend, threads, messages = setup_vtk()
    # Imported here, once, so that no method's first frame pays for loading a module that an
    # earlier method in the same process has already loaded.
    import projectedtetra  # noqa: F401
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
    import vtkmodules.vtkRenderingVolume  # noqa: F401
    import vtkmodules.vtkFiltersCore  # noqa: F401
    return backend, threads, messages


def open_window(size, background):
    """An offscreen window with one renderer, its context made by an empty Render (not timed)."""
    from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(size, size)
    renderer = vtkRenderer()
    renderer.SetBackground(background)
    window.AddRenderer(renderer)
    # vtkOpenGLProjectedTetrahedraMapper draws nothing in the very first Render of a new window.
    window.Render()
    return window, renderer


def trim_heap():
    """Hands freed heap back to the OS (glibc), so the next method's RSS baseline is not inflated
    by what the previous one freed. Returns False where there is no malloc_trim."""
    import gc
    gc.collect()
    try:
        import ctypes
        ctypes.CDLL("libc.so.6").malloc_trim(0)
        return True
    except (OSError, AttributeError):
        return False


class ResultLog:
    """One JSON object per line, flushed at once: what a method measured survives the process."""

    def __init__(self, path):
        self.f = open(path, "a")

    def __call__(self, **record):
        record.setdefault("t", time.monotonic())
        self.f.write(json.dumps(clean(record)) + "\n")
        self.f.flush()


def run_worker(spec_path):
    with open(spec_path) as f:
        spec = json.load(f)
    backend, threads, messages = worker_prelude()
    emit = ResultLog(spec["result_path"])
    if spec.get("paired"):
        return run_paired(spec, emit, messages)
    abort_at = os.environ.get("PTBENCH_TEST_ABORT", "")  # test hook: method[:view]
    mesh = read_vtu(spec["mesh_path"])
    emit(event="worker", smp_backend=backend, smp_threads=threads, pid=os.getpid())
    for view, v in spec["views"].items():
        window, renderer = open_window(spec["size"], v["tf"]["background"])
        if spec.get("report_gl"):
            caps = window.ReportCapabilities()
            emit(event="gl", gl=[l.strip() for l in caps.splitlines() if l.strip().startswith(
                ("OpenGL renderer string", "OpenGL version string"))])
        for position, method in enumerate(spec["methods"], start=1):
            emit(event="start", method=method, view=view, load1=os.getloadavg()[0])
            if abort_at and abort_at in (method, "%s:%s" % (method, view)):
                os.abort()  # what VTK's failed assertions do (SIGABRT), to test the recovery
            t = time.perf_counter()
            info = measure_method(method, mesh, view, v, window, renderer, spec, messages)
            info["position"] = position
            info["wall_s"] = time.perf_counter() - t
            emit(event="done", method=method, view=view, info=info)
        renderer.RemoveAllViewProps()
        window.Finalize()
        del renderer, window
    return 0


def measure_method(method, mesh, view, v, window, renderer, spec, messages):
    """One method on an open window: setup and first frame, orbit, images, peak memory.

    The volume is added to the renderer, measured, removed and its mapper's graphics resources
    released, so that the next method finds the window as this one did (the window's shader
    cache is emptied too: every method compiles its own shaders, as in a new window).
    """
    import numpy as np
    from vtkmodules.vtkRenderingCore import vtkVolume
    size, frames = spec["size"], spec["frames"]
    ours = METHODS[method]["family"] == "ours"
    memory_only = spec.get("memory_only", False)
    info = dict(view=view, notes=[])
    camera = renderer.GetActiveCamera()
    apply_camera(v["camera"], camera)
    prop = make_property(v["tf"])
    # vtkStringOutputWindow keeps everything (GetOutput does not clear it, and Initialize is not
    # wrapped): this method's messages are what comes after this mark.
    mark = len(messages.GetOutput() or "")
    info["heap_trimmed"] = trim_heap()
    reset_peak_rss()
    rss0 = proc_status("VmRSS")
    info["rss_before_mib"] = rss0
    t0 = time.perf_counter()
    try:
        mapper = make_mapper(method, mesh, info)
    except NotImplementedError as e:
        info["status"] = "skipped"
        info["notes"].append(str(e))
        return info
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer.AddVolume(volume)
    window.Render()
    window.WaitForCompletion()
    info["first_frame_s"] = time.perf_counter() - t0
    image = grab(window, size)
    if ours:
        info["first_stages"] = [mapper.GetLastSortTime(), mapper.GetLastDecomposeTime(),
                                mapper.GetLastDrawTime(), mapper.GetLastRenderTime()]
        info["triangles"] = mapper.GetNumberOfTrianglesDrawn()
        info["cells_behind_eye"] = mapper.GetNumberOfCellsBehindEye()
        if METHODS[method]["order"] in ("abuffer", "auto"):
            info["abuffer_fragments"] = mapper.GetLastABufferFragments()
    abuffer = ours and METHODS[method]["order"] in ("abuffer", "auto")
    first_fell_back = abuffer and mapper.GetLastFrameFellBack()
    times, stages, fallbacks, used = [], [], 0, set()
    start = time.perf_counter()
    for f in range(frames):
        camera.Azimuth(1.0)
        t = time.perf_counter()
        window.Render()
        window.WaitForCompletion()
        times.append(time.perf_counter() - t)
        if ours:
            stages.append([mapper.GetLastSortTime(), mapper.GetLastDecomposeTime(),
                           mapper.GetLastDrawTime(), mapper.GetLastRenderTime()])
        if ours and hasattr(mapper, "GetLastOrderingUsed"):
            used.add(mapper.GetOrderingName(mapper.GetLastOrderingUsed()))
        if abuffer:
            fallbacks += int(mapper.GetLastFrameFellBack())
            info["abuffer_fragments"] = max(info["abuffer_fragments"],
                                            mapper.GetLastABufferFragments())
        if (f + 1 >= spec["min_frames"] and time.perf_counter() - start > spec["max_orbit_s"]
                and f + 1 < frames):
            info["notes"].append("orbit cut at %d of %d frames (over %.0f s)"
                                 % (f + 1, frames, spec["max_orbit_s"]))
            break
    info["frame_times"] = times
    if ours:
        info["stages"] = stages
        if used:
            info["ordering_used"] = "+".join(sorted(used))
            if METHODS[method]["order"] == "auto":
                info["notes"].append("automatic ordering drew with " + info["ordering_used"])
    if abuffer:
        info["abuffer_fallback_frames"] = fallbacks
        if fallbacks:
            info["notes"].append("A-buffer over budget on %d of %d orbit frames (drawn again in "
                                 "cell order)" % (fallbacks, len(times)))
    if first_fell_back:
        # The first frame outgrew the A-buffer's first allocation and was drawn in cell
        # order; the image compared is a frame at the same camera once it has grown.
        apply_camera(v["camera"], camera)
        window.Render()
        window.WaitForCompletion()
        if not mapper.GetLastFrameFellBack():
            image = grab(window, size)
            info["notes"].append("first frame drawn in cell order (A-buffer growing); image "
                                 "from a later frame at the same camera")
        else:
            info["notes"].append("A-buffer over budget at the scene camera: image in cell order")
    prefix = os.path.join(spec["image_dir"], "%s-%s-%s" % (spec["scene"], method, view))
    if ours and spec.get("vtk_model", True):
        # The same first view under VTK's opacity model: one more frame, untimed.
        apply_camera(v["camera"], camera)
        mapper.SetOpacityModel(0)
        window.Render()
        window.WaitForCompletion()
        if not memory_only:
            np.save(prefix + "-vtkmodel.npy", grab(window, size))
            info["image_vtk_model"] = prefix + "-vtkmodel.npy"
    info["mem_peak_mib"] = proc_status("VmHWM")
    info["mem_delta_mib"] = info["mem_peak_mib"] - rss0
    if not memory_only:
        np.save(prefix + ".npy", image)
        info["image"] = prefix + ".npy"
    text = (messages.GetOutput() or "")[mark:]
    if "ERROR" in text:
        info["status"] = "vtk-error"
        info["notes"].append(summarize_vtk_messages(text))
    else:
        info["status"] = "ok"
        if "Warning" in text:
            info["notes"].append(summarize_vtk_messages(text))
    renderer.RemoveVolume(volume)
    mapper.ReleaseGraphicsResources(window)
    window.GetShaderCache().ReleaseGraphicsResources(window)
    del volume, mapper
    return info


def run_paired(spec, emit, messages):
    """Two methods on one window, frames interleaved A B B A ... on the same orbit.

    Both volumes stay in the renderer; before each frame the one not measured is hidden
    (vtkVolume visibility 0: the renderer does not call its mapper). Every frame f turns the
    camera by 1 degree and renders both methods at that camera, A then B for even f, B then A
    for odd f. The ratio of their medians is what the targets quote: the load from other jobs
    on the machine drifts over seconds, and interleaving exposes both methods to the same drift.

    Checked on the way: the hidden mapper's TimeToDraw never changes during the other's frames
    (it did not run), and A's frames with B hidden take what they take with B out of the
    renderer (toggle_ratio, interleaved, near 1 where hiding adds no work).
    With spec["one_window"] false, each method has its own window instead (the old design).
    """
    import numpy as np
    size, frames = spec["size"], spec["frames"]
    mesh = read_vtu(spec["mesh_path"])
    (view, v), = spec["views"].items()
    one_window = spec.get("one_window", True)
    shared = open_window(size, v["tf"]["background"]) if one_window else None
    if shared:
        apply_camera(v["camera"], shared[1].GetActiveCamera())
    sides = []
    from vtkmodules.vtkRenderingCore import vtkVolume
    for method in spec["paired"]:
        emit(event="start", method=method, view=view, load1=os.getloadavg()[0])
        window, renderer = shared or open_window(size, v["tf"]["background"])
        if not shared:
            apply_camera(v["camera"], renderer.GetActiveCamera())
        mapper = make_mapper(method, mesh, {})
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(make_property(v["tf"]))
        for s in sides:
            s["volume"].SetVisibility(0)
        renderer.AddVolume(volume)
        window.Render()  # setup and first frame, not counted
        window.WaitForCompletion()
        sides.append(dict(method=method, window=window, renderer=renderer, mapper=mapper,
                          volume=volume, camera=renderer.GetActiveCamera(), times=[]))

    def show(side):
        for s in sides:
            s["volume"].SetVisibility(1 if s is side else 0)

    def frame(side):
        """Renders side alone; returns its time and whether every hidden mapper stayed idle."""
        show(side)
        hidden = [(s["mapper"], s["mapper"].GetTimeToDraw()) for s in sides if s is not side]
        t = time.perf_counter()
        side["window"].Render()
        side["window"].WaitForCompletion()
        dt = time.perf_counter() - t
        return dt, all(m.GetTimeToDraw() == before for m, before in hidden)

    result = dict(view=view, one_window=one_window)
    idle = True
    if one_window and len(sides) == 2:
        # Toggle check: A with B hidden against A with B out of the renderer, interleaved.
        a, b = sides
        camera = a["camera"]
        frame(a)  # A's first frame since B's setup, not counted
        hidden_t, removed_t = [], []
        for k in range(spec.get("toggle_frames", 4)):
            for state in (("hidden", "removed") if k % 2 == 0 else ("removed", "hidden")):
                camera.Azimuth(1.0)  # a new camera every frame: no mapper skips its sort
                if state == "removed":
                    a["renderer"].RemoveVolume(b["volume"])
                dt, ok = frame(a)
                (removed_t if state == "removed" else hidden_t).append(dt)
                idle = idle and ok
                if state == "removed":
                    a["renderer"].AddVolume(b["volume"])
        result["toggle_hidden_s"] = float(np.median(hidden_t))
        result["toggle_removed_s"] = float(np.median(removed_t))
        result["toggle_ratio"] = result["toggle_hidden_s"] / result["toggle_removed_s"]
        for side in sides:  # back to where the orbit starts; B set up again if removal released it
            apply_camera(v["camera"], side["camera"])
        frame(b)
    start = time.perf_counter()
    for f in range(frames):
        if shared:
            shared[1].GetActiveCamera().Azimuth(1.0)
        for side in (sides if f % 2 == 0 else sides[::-1]):
            if not shared:
                side["camera"].Azimuth(1.0)
            dt, ok = frame(side)
            side["times"].append(dt)
            idle = idle and ok
        if f + 1 >= spec["min_frames"] and time.perf_counter() - start > spec["paired_max_s"]:
            break
    result["paired"] = {s["method"]: s["times"] for s in sides}
    result["hidden_mapper_idle"] = idle if one_window else None
    emit(event="paired", **result)
    return 0


def summarize_vtk_messages(text):
    """The first VTK message, one line, without the file/line header."""
    lines = [l.strip() for l in text.splitlines() if l.strip()]
    keep = [l for l in lines if not l.startswith(("ERROR: In", "Warning: In", "Generic Warning"))]
    first = keep[0] if keep else (lines[0] if lines else "")
    first = first.split("): ", 1)[-1] if "): " in first else first
    return ("VTK: " + first)[:200]


# ---------------------------------------------------------------------------
# Driver

def build_stamp():
    """(path, mtime) of our libraries as this process mapped them: a rebuild during the run shows."""
    import projectedtetra  # noqa: F401
    with open("/proc/self/maps") as f:
        libs = sorted({l.split()[-1] for l in f if "libvtkPT" in l})
    return [(p, os.path.getmtime(p)) for p in libs if os.path.exists(p)]


def machine_description():
    model, cores = platform.processor() or "?", os.cpu_count()
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    mem = ""
    try:
        with open("/proc/meminfo") as f:
            mem = "%.0f GiB" % (int(f.readline().split()[1]) / 1024 ** 2)
    except OSError:
        pass
    rev = ""
    try:
        rev = subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"],
                             capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", REPO, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        if rev and dirty:
            rev += " + uncommitted changes"
    except OSError:
        pass
    return dict(cpu=model, cores=cores, memory=mem, kernel=platform.release(),
                python=sys.version.split()[0], source=rev)


def describe_exit(rc):
    if rc is not None and rc < 0:
        import signal
        try:
            return "signal %s" % signal.Signals(-rc).name
        except ValueError:
            return "signal %d" % -rc
    return "exit %s" % rc


def worker_spec(scene, view, cfg, image_dir, **extra):
    spec = dict(scene=scene["name"], size=cfg["size"], frames=cfg["frames"],
                min_frames=min(cfg["frames"], MIN_ORBIT_FRAMES), max_orbit_s=cfg["max_orbit_s"],
                paired_max_s=cfg.get("paired_max_s", 2 * cfg["max_orbit_s"]),
                mesh_path=scene["mesh_path"], views={view: scene["views"][view]},
                image_dir=image_dir)
    spec.update(extra)
    return spec


def start_worker(spec, cache, env, log_path):
    fd, spec_path = tempfile.mkstemp(prefix="spec-", suffix=".json", dir=cache)
    os.close(fd)
    spec["result_path"] = spec_path.replace("spec-", "result-")
    with open(spec_path, "w") as f:
        json.dump(spec, f)
    open(spec["result_path"], "w").close()
    logf = open(log_path, "w")
    proc = subprocess.Popen([sys.executable, os.path.abspath(__file__), "--worker", spec_path],
                            env=env, stdout=logf, stderr=subprocess.STDOUT)
    return proc, logf, spec_path


class RecordReader:
    """Reads the worker's result file as it grows, one JSON record per complete line."""

    def __init__(self, path):
        self.path, self.offset, self.partial = path, 0, ""

    def new(self):
        try:
            with open(self.path) as f:
                f.seek(self.offset)
                text = f.read()
                self.offset = f.tell()
        except OSError:
            return []
        text, self.partial = self.partial + text, ""
        lines = text.split("\n")
        self.partial = lines.pop()  # "" after a complete line; else a line still being written
        out = []
        for line in lines:
            try:
                out.append(json.loads(line))
            except ValueError:
                pass
        return out


def run_workers(scene, view, methods, cfg, cache, env, image_dir, timeouts, separate=False,
                report_gl=False, memory_only=False, on_result=None):
    """Runs methods on one scene and view in worker processes; -> ({method: outcome}, gl).

    Shared (the default): one worker renders every method in turn on its one window. Each
    method's result is in the result file as soon as it is measured; if the worker dies (VTK's
    ZSweep aborts the process on some inputs) or a method runs past its timeout (the worker is
    killed), that method is marked crashed or timeout and a new worker runs the methods not yet
    run. separate: one worker per method, each with its own window (--separate-processes).
    An outcome is dict(status, info, load1, worker, wall_s).
    """
    pending = list(methods)
    out, gl, n = {}, None, 0
    while pending:
        batch = pending[:1] if separate else list(pending)
        n += 1
        tag = "%s-%s-%s" % (scene["name"], view, batch[0] if separate else "shared-%d" % n)
        if memory_only:
            tag += "-memory"
        log_path = os.path.join(image_dir, tag + ".log")
        spec = worker_spec(scene, view, cfg, image_dir, methods=batch, memory_only=memory_only,
                           report_gl=report_gl and gl is None)
        if memory_only:
            spec.update(frames=1, min_frames=1, max_orbit_s=0)
        proc, logf, spec_path = start_worker(spec, cache, env, log_path)
        reader = RecordReader(spec["result_path"])
        current, since, started, load = None, time.monotonic(), False, None
        worker_name = "own" if separate else "shared-%d" % n
        timed_out = None
        while True:
            try:
                rc = proc.wait(timeout=0.5)
            except subprocess.TimeoutExpired:
                rc = None
            for rec in reader.new():
                ev = rec.get("event")
                if ev == "gl":
                    gl = rec["gl"]
                elif ev == "start":
                    current, since, started = rec["method"], rec["t"], True
                    load = rec.get("load1")
                elif ev == "done":
                    m = rec["method"]
                    info = rec["info"]
                    out[m] = dict(status=info.get("status", "ok"), info=info, load1=load,
                                  worker=worker_name, wall_s=info.get("wall_s"))
                    if m in pending:
                        pending.remove(m)
                    current, since = None, rec["t"]
                    if on_result:
                        on_result(m, out[m])
            if rc is not None:
                break
            limit = timeouts.get(current, cfg["timeout"]) if current else cfg["timeout"]
            if time.monotonic() - since > limit:
                proc.kill()
                proc.wait()
                timed_out = limit
                break
        logf.close()
        for p in (spec_path, spec["result_path"]):
            if os.path.exists(p):
                os.remove(p)
        if current is not None:  # died or killed inside a method
            status = ("timeout (%d s)" % timed_out if timed_out is not None else
                      "crashed (%s, see %s)" % (describe_exit(rc), log_path))
            out[current] = dict(status=status, info=None, load1=load, worker=worker_name,
                                wall_s=None)
            pending.remove(current)
            if on_result:
                on_result(current, out[current])
        elif pending and (not started or rc == 0 or separate):
            # Died (or hung) before its first method, or exited without running them: the
            # methods left would fail the same way; mark them instead of starting again.
            why = ("timeout (%d s) before the first method" % timed_out if timed_out is not None
                   else "crashed (%s, see %s)" % (describe_exit(rc), log_path) if rc
                   else "no result (see %s)" % log_path)
            for m in batch:
                if m in pending:
                    out[m] = dict(status=why, info=None, load1=None, worker=worker_name,
                                  wall_s=None)
                    pending.remove(m)
                    if on_result:
                        on_result(m, out[m])
        # else: died between two methods (after one's result, before the next started):
        # a new worker runs the rest.
    return out, gl


def run_pair(scene, view, a, b, cfg, cache, env, image_dir, one_window=True):
    """The interleaved pair (run_paired) in its own worker; -> (result or None, status, load)."""
    spec = worker_spec(scene, view, cfg, image_dir, paired=[a, b], one_window=one_window,
                       frames=cfg.get("paired_frames", cfg["frames"]))
    log_path = os.path.join(image_dir, "%s-%s-paired-%s-%s.log" % (scene["name"], view, a, b))
    load = os.getloadavg()[0]
    proc, logf, spec_path = start_worker(spec, cache, env, log_path)
    status = "ok"
    try:
        rc = proc.wait(timeout=cfg["timeout"])
        if rc != 0:
            status = "crashed (%s, see %s)" % (describe_exit(rc), log_path)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        status = "timeout (%d s)" % cfg["timeout"]
    logf.close()
    result = None
    for rec in RecordReader(spec["result_path"]).new():
        if rec.get("event") == "paired":
            result = rec
    for p in (spec_path, spec["result_path"]):
        if os.path.exists(p):
            os.remove(p)
    if result is None and status == "ok":
        status = "no result (see %s)" % log_path
    return result, status, load


def skip_reason(cfg, mode, scene, method, view):
    """Why the mode does not run method on this scene and view, or None (--no-skip: never)."""
    if cfg.get("no_skip"):
        return None
    limit = cfg.get("max_tets", {}).get(method)
    if limit and scene["tets"] > limit:
        return "%s mode runs %s up to %s tetrahedra (--full or --no-skip runs it)" % (
            mode, method, human(limit))
    if (method, view) in cfg.get("skip_views", ()):
        return ("%s mode skips %s with the eye inside the mesh: it did not finish a frame in 600 s "
                "in a trial (--full or --no-skip tries it for %d s)"
                % (mode, method, cfg["view_timeout"][(method, view)]))
    return None


def log_row(row):
    m, v = row["method"], row["view"]
    if row.get("median_s") is not None:
        extra = ""
        if row.get("sort_s") is not None:
            extra = " [sort %.1f, decompose %.1f, draw %.1f ms]" % (
                1e3 * row["sort_s"], 1e3 * row["decompose_s"], 1e3 * row["draw_s"])
        log("  %-17s %-10s first %6.3f s, median %7.1f ms (%d frames)%s, %.1f dB, "
            "peak %+.0f MiB, load %.1f, %.0f s, %s%s" % (
                m, v, row["first_frame_s"], 1e3 * row["median_s"], row["frames"], extra,
                row["psnr_db"], row["mem_delta_mib"] or 0, row["load1"],
                row.get("worker_wall_s") or 0, row.get("worker", "?"),
                "; " + row["notes"] if row.get("notes") else ""))
    else:
        log("  %-17s %-10s %s %s" % (m, v, row["status"], row.get("notes", "")))


def summarize_view(scene, view, method, cfg, info, status, load, refs):
    import numpy as np
    m = METHODS[method]
    row = dict(series="scaling" if scene["name"].startswith("star-") else "scenes",
               scene=scene["name"], view=view, tetrahedra=scene["tets"], method=method,
               family=m["family"], label=m["label"], model=compared_model(method),
               width=cfg["size"], height=cfg["size"], load1=round(load, 2))
    if info is None or info.get("status") == "skipped":
        row["status"] = status if info is None else "skipped"
        row["notes"] = "; ".join(info["notes"]) if info else ""
        return row
    times = info.get("frame_times", [])
    row.update(status=info.get("status", status), first_frame_s=info.get("first_frame_s"),
               frames=len(times), median_s=float(np.median(times)) if times else None,
               min_s=min(times) if times else None, max_s=max(times) if times else None,
               q1_s=percentile(times, 25), q3_s=percentile(times, 75),
               mem_peak_mib=info.get("mem_peak_mib"), mem_delta_mib=info.get("mem_delta_mib"),
               position=info.get("position"))
    if times:
        row["fps"] = 1.0 / row["median_s"]
    if info.get("stages"):
        s = np.array(info["stages"])
        row.update(sort_s=float(np.median(s[:, 0])), decompose_s=float(np.median(s[:, 1])),
                   draw_s=float(np.median(s[:, 2])), mapper_s=float(np.median(s[:, 3])))
        row["first_sort_s"], row["first_decompose_s"], row["first_draw_s"], row["first_mapper_s"] = \
            info["first_stages"]
        row["triangles"] = info.get("triangles")
        row["ordering_used"] = info.get("ordering_used")
        row["cells_behind_eye"] = info.get("cells_behind_eye")
    if "abuffer_fragments" in info:
        row["abuffer_fragments"] = info["abuffer_fragments"]
        row["abuffer_fallback_frames"] = info.get("abuffer_fallback_frames")
    if "resample_s" in info:
        row["setup_s"] = info["resample_s"]
    ref = refs[row["model"]]
    img = np.load(info["image"])
    row["rmse"], row["psnr_db"], row["max_err"], row["bad_px"] = image_errors(img, ref)
    row["image"] = info["image"]
    if info.get("image_vtk_model"):
        r2 = image_errors(np.load(info["image_vtk_model"]), refs["vtk"])
        row["rmse_vtk_model"], row["psnr_vtk_model_db"], row["max_err_vtk_model"] = r2[:3]
    row["notes"] = "; ".join(info.get("notes", []))
    return row


CSV_FIELDS = ["series", "scene", "view", "tetrahedra", "method", "family", "model", "width",
              "height", "status", "first_frame_s", "setup_s", "frames", "median_s", "min_s",
              "q1_s", "q3_s", "max_s", "fps", "sort_s", "decompose_s", "draw_s", "mapper_s",
              "first_sort_s", "first_decompose_s", "first_draw_s", "first_mapper_s",
              "mem_peak_mib", "mem_delta_mib", "mem_from", "mem_shared_peak_mib",
              "mem_shared_delta_mib", "mem_shared_rss_before_mib", "rmse", "psnr_db", "max_err",
              "bad_px",
              "rmse_vtk_model", "psnr_vtk_model_db", "max_err_vtk_model", "triangles",
              "cells_behind_eye", "ordering_used", "abuffer_fragments", "abuffer_fallback_frames",
              "load1", "worker", "position", "worker_wall_s", "notes", "label"]


def fmt_csv(v):
    if isinstance(v, float):
        if math.isnan(v) or math.isinf(v):
            return ""
        return "%.6g" % v
    return "" if v is None else v


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: fmt_csv(r.get(k)) for k in CSV_FIELDS})


def get(rows, scene, view, method):
    for r in rows:
        if r["scene"] == scene and r["view"] == view and r["method"] == method \
                and r.get("median_s") is not None:
            return r
    return None


def compute_targets(rows, paired_rows=()):
    """The issue's targets, as ratios measured in this run (not asserted).

    Time ratios come from the interleaved runs (run_paired) where there is one, else from the
    two methods' own runs (one after the other, not interleaved); PSNR from the methods' own
    runs. The JSON keys separate_runs_* keep their names: those ratios, not interleaved.
    """
    def pair(scene, view, a, b):
        for p in paired_rows:
            if (p["scene"], p["view"], p["a"], p["b"]) == (scene, view, a, b):
                return p
        return None

    out = {"exact_vs_vtk_pt": [], "classic_vs_vtk_pt_500k": None}
    for r in rows:
        if r["method"] != "exact-centroid" or r.get("median_s") is None \
                or (r["series"] != "scenes" and len({x["series"] for x in rows}) > 1):
            continue
        v = get(rows, r["scene"], r["view"], "vtk-pt")
        if not v:
            continue
        p = pair(r["scene"], r["view"], "exact-centroid", "vtk-pt")
        separate = r["median_s"] / v["median_s"]
        ratio = p["ratio_a_over_b"] if p else separate
        gain = r["psnr_db"] - v["psnr_db"]
        out["exact_vs_vtk_pt"].append(dict(
            scene=r["scene"], view=r["view"], tetrahedra=r["tetrahedra"],
            exact_s=p["a_median_s"] if p else r["median_s"],
            vtk_pt_s=p["b_median_s"] if p else v["median_s"], time_ratio=ratio,
            interleaved=bool(p), separate_runs_ratio=separate,
            exact_psnr_db=r["psnr_db"], vtk_pt_psnr_db=v["psnr_db"], psnr_gain_db=gain,
            exact_stages_s=[r.get("sort_s"), r.get("decompose_s"), r.get("draw_s")],
            exact_mapper_s=r.get("mapper_s"), met=ratio <= 1.0 and gain >= 10.0))
    scal = [r for r in rows if r["series"] == "scaling" and r["method"] == "classic-centroid"
            and r.get("median_s") is not None]
    if scal:
        best = min(scal, key=lambda r: abs(math.log(r["tetrahedra"] / 5e5)))
        v = get(rows, best["scene"], best["view"], "vtk-pt")
        if v and 2.5e5 <= best["tetrahedra"] <= 1e6:
            p = pair(best["scene"], best["view"], "classic-centroid", "vtk-pt")
            separate = v["median_s"] / best["median_s"]
            sp = 1.0 / p["ratio_a_over_b"] if p else separate
            out["classic_vs_vtk_pt_500k"] = dict(
                scene=best["scene"], tetrahedra=best["tetrahedra"],
                classic_s=p["a_median_s"] if p else best["median_s"],
                vtk_pt_s=p["b_median_s"] if p else v["median_s"], speedup=sp, interleaved=bool(p),
                separate_runs_speedup=separate, met=sp >= 5.0,
                classic_stages_s=[best.get("sort_s"), best.get("decompose_s"), best.get("draw_s")],
                classic_mapper_s=best.get("mapper_s"), classic_own_run_s=best["median_s"],
                classic_psnr_db=best.get("psnr_db"), vtk_pt_psnr_db=v.get("psnr_db"))
    out["paired"] = list(paired_rows)
    return out


def design_text(separate, memory_processes):
    if separate:
        return ("Processes: one worker per scene, view and method, each with its own window "
                "(--separate-processes), memory from that worker; the target pairs interleaved "
                "on two windows in one worker.")
    return ("Processes: one worker per scene and view renders every method in turn on one window "
            "(`worker` shared-1; shared-2... after a crash or timeout, for the methods left); "
            "memory (mem_peak_mib, mem_delta_mib) from %s; the target pairs interleaved on one "
            "window in one worker." % (
                "a short worker per method but the first of each shared worker (mem_from; "
                "mem_shared_* from the shared worker)"
                if memory_processes else "the shared worker (mem_from), which keeps what "
                "earlier methods freed and can understate a method's peak"))


def stage_text(stages, total):
    names = ("sort", "classify+decompose", "draw")
    parts = []
    for n, s in zip(names, stages):
        if s is not None:
            parts.append("%s %.1f ms (%.0f%%)" % (n, 1e3 * s, 100 * s / total if total else 0))
    return ", ".join(parts)


def targets_text(t):
    lines = []
    ex = t["exact_vs_vtk_pt"]
    if ex:
        lines.append("Target 1: exact (centroid order) against vtkOpenGLProjectedTetrahedraMapper on "
                     "the same scene: no slower, and +10 dB PSNR (both under linear-tau). Times: "
                     "the two interleaved frame by frame on one window (ABBA), median; in "
                     "brackets the ratio of their own, not interleaved, runs.")
        lines.append("")
        lines.append("| scene/view | tets | exact ms | vtk-pt ms | time ratio | exact dB | vtk-pt dB "
                     "| gain dB | met | exact's stages (own run) |")
        lines.append("|---|---:|---:|---:|---:|---:|---:|---:|---|---|")
        for e in ex:
            lines.append("| %s/%s | %d | %.1f | %.1f | %.2fx (%.2fx) | %.1f | %.1f | %+.1f | %s | %s |" % (
                e["scene"], e["view"], e["tetrahedra"], 1e3 * e["exact_s"], 1e3 * e["vtk_pt_s"],
                e["time_ratio"], e["separate_runs_ratio"], e["exact_psnr_db"], e["vtk_pt_psnr_db"],
                e["psnr_gain_db"], "yes" if e["met"] else "no",
                stage_text(e["exact_stages_s"], e["exact_mapper_s"])))
        ratios = [e["time_ratio"] for e in ex]
        gains = [e["psnr_gain_db"] for e in ex]
        gm = math.exp(sum(math.log(r) for r in ratios) / len(ratios))
        lines.append("")
        lines.append("Over %d scene-views: exact takes %.2fx vtk-pt's time (geometric mean; range "
                     "%.2f-%.2fx), PSNR gain median %+.1f dB (range %+.1f to %+.1f); both targets "
                     "met on %d of %d, the PSNR target on %d."
                     % (len(ex), gm, min(ratios), max(ratios), sorted(gains)[len(gains) // 2],
                        min(gains), max(gains), sum(e["met"] for e in ex), len(ex),
                        sum(g >= 10 for g in gains)))
    c = t["classic_vs_vtk_pt_500k"]
    if c:
        lines.append("")
        lines.append("Target 2: classic (centroid order) against vtkOpenGLProjectedTetrahedraMapper "
                     "at 500 thousand tetrahedra: 5x faster.")
        lines.append("")
        lines.append("%s (%d tets), interleaved: classic %.1f ms, vtk-pt %.1f ms per frame: %.2fx "
                     "faster (own runs, not interleaved: %.2fx); target 5x %s. Classic's stages (own run, "
                     "%.1f ms in the mapper): %s." % (
                         c["scene"], c["tetrahedra"], 1e3 * c["classic_s"], 1e3 * c["vtk_pt_s"],
                         c["speedup"], c["separate_runs_speedup"],
                         "met" if c["met"] else "missed by %.2fx" % (5.0 / c["speedup"]),
                         1e3 * (c["classic_mapper_s"] or 0),
                         stage_text(c["classic_stages_s"], c["classic_mapper_s"])))
    return "\n".join(lines)


def headline_table(rows, methods):
    views = []
    for r in rows:
        if r["series"] == "scenes" and (r["scene"], r["view"]) not in views:
            views.append((r["scene"], r["view"]))
    if not views:
        views = []
        for r in rows:
            if (r["scene"], r["view"]) not in views:
                views.append((r["scene"], r["view"]))
    head = "| method | " + " | ".join("%s/%s" % v for v in views) + " |"
    lines = [head, "|---|" + "---:|" * len(views)]
    for m in methods:
        cells = []
        for s, v in views:
            r = get(rows, s, v, m)
            if r is None:
                cells.append("-")
            else:
                cells.append("%.0f ms / %.1f dB" % (1e3 * r["median_s"], r["psnr_db"])
                             if r["median_s"] >= 0.01 else
                             "%.1f ms / %.1f dB" % (1e3 * r["median_s"], r["psnr_db"]))
        lines.append("| %s | %s |" % (m, " | ".join(cells)))
    return "\n".join(lines)


def scaling_table(rows, methods):
    sizes = sorted({r["tetrahedra"] for r in rows if in_scaling(r)})
    if not sizes:
        return ""
    lines = ["| method | " + " | ".join("%s tets" % human(n) for n in sizes) + " |",
             "|---|" + "---:|" * len(sizes)]
    for m in methods:
        cells = []
        for n in sizes:
            r = [x for x in rows if in_scaling(x) and x["tetrahedra"] == n
                 and x["method"] == m and x.get("median_s") is not None]
            cells.append("%.0f ms" % (1e3 * r[0]["median_s"]) if r else "-")
        if any(c != "-" for c in cells):
            lines.append("| %s | %s |" % (m, " | ".join(cells)))
    return "\n".join(lines)


def in_scaling(r):
    """The binary stars, the built-in scene's own view among them (same transfer function, camera)."""
    return r["series"] == "scaling" or (r["scene"] == "builtin" and r["view"] == "paper")


def human(n):
    return "%.0fk" % (n / 1e3) if n < 1e6 else "%.1fM" % (n / 1e6)


# ---------------------------------------------------------------------------
# Charts

def save_png(fig, path, limit=300_000):
    """Saves at decreasing dpi until the file is under limit bytes."""
    import matplotlib.pyplot as plt
    for dpi in (110, 90, 75, 60, 50):
        fig.savefig(path, dpi=dpi)
        if os.path.getsize(path) < limit:
            break
    plt.close(fig)


def chart_pareto(rows, methods, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    views = []
    for r in rows:
        if r["series"] == "scenes" and r.get("median_s") is not None \
                and (r["scene"], r["view"]) not in views:
            views.append((r["scene"], r["view"]))
    if not views:
        views = sorted({(r["scene"], r["view"]) for r in rows if r.get("median_s") is not None})
    n = max(1, len(views))
    cols = min(4, n)
    nrows = (n + cols - 1) // cols
    fig, axes = plt.subplots(nrows, cols, figsize=(3.6 * cols, 3.0 * nrows + 0.9), squeeze=False)
    for ax, (s, v) in zip(axes.flat, views):
        pts = []
        for m in methods:
            r = get(rows, s, v, m)
            if r is None:
                continue
            c, mk = STYLE[m]
            ax.scatter(1e3 * r["median_s"], r["psnr_db"], color=c, marker=mk, s=42,
                       edgecolor="k", linewidth=0.4, zorder=3, label=m)
            pts.append((1e3 * r["median_s"], r["psnr_db"]))
        front, best = [], -1e9
        for t, p in sorted(pts):
            if p > best:
                front.append((t, p))
                best = p
        if front:
            xs, ys = zip(*front)
            ax.step(xs, ys, where="post", color="k", lw=0.9, alpha=0.6, zorder=2)
        ax.set_xscale("log")
        tets = next(r["tetrahedra"] for r in rows if r["scene"] == s)
        ax.set_title("%s / %s (%s tets)" % (s, v, human(tets)), fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.tick_params(labelsize=7)
        ax.set_xlabel("median ms / frame (log)", fontsize=8)
        ax.set_ylabel("PSNR dB", fontsize=8)
    spare = list(axes.flat)[len(views):]
    for ax in spare:
        ax.axis("off")
    handles = [plt.Line2D([], [], color=STYLE[m][0], marker=STYLE[m][1], ls="", mec="k", mew=0.4,
                          label=m) for m in methods]
    fig.suptitle("Time per frame against PSNR, one point per method (Pareto front: black steps)",
                 fontsize=10)
    if spare:  # the legend in the empty panels
        spare[0].legend(handles=handles, loc="center left", ncol=1 + (len(spare) > 1) +
                        (len(spare) > 2), fontsize=8, frameon=False)
        fig.tight_layout(rect=(0, 0, 1, 0.95))
    else:
        fig.legend(handles=handles, loc="lower center", ncol=min(6, len(methods)), fontsize=7,
                   frameon=False)
        fig.tight_layout(rect=(0, 0.9 / (3.0 * nrows + 0.9) + 0.04, 1, 0.96))
    save_png(fig, path)


def chart_scaling(rows, methods, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    scal = [r for r in rows if in_scaling(r) and r.get("median_s") is not None]
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for m in methods:
        pts = sorted((r["tetrahedra"], r["median_s"], r["min_s"], r["max_s"])
                     for r in scal if r["method"] == m)
        if not pts:
            continue
        n, t, lo, hi = map(np.array, zip(*pts))
        c, mk = STYLE[m]
        ax.errorbar(n, 1e3 * t, yerr=[1e3 * (t - lo), 1e3 * (hi - t)], color=c, marker=mk,
                    capsize=2, label=m, lw=1.2, ms=5, mec="k", mew=0.4)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("tetrahedra")
    ax.set_ylabel("median ms / frame (bars: min-max)")
    ax.set_title("Scaling: binary star, %dx%d" % (rows[0]["width"], rows[0]["height"]), fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    # Stage breakdown of our methods
    for m, ls in (("classic-centroid", "-"), ("exact-centroid", "--")):
        pts = sorted((r["tetrahedra"], r.get("sort_s"), r.get("decompose_s"), r.get("draw_s"))
                     for r in scal if r["method"] == m and r.get("sort_s") is not None)
        if not pts:
            continue
        n, so, de, dr = map(np.array, zip(*pts))
        for val, name, col in ((so, "sort", "#8c564b"), (de, "classify+decompose", "#e377c2"),
                               (dr, "draw", "#17becf")):
            ax2.plot(n, 1e3 * val, ls=ls, color=col, marker="o", ms=3,
                     label="%s: %s" % (m.split("-")[0], name))
    ax2.set_xscale("log")
    ax2.set_yscale("log")
    ax2.set_xlabel("tetrahedra")
    ax2.set_ylabel("median ms / frame")
    ax2.set_title("Our mapper's stage timers (SynchronizeTiming on)", fontsize=10)
    ax2.grid(True, which="both", alpha=0.3)
    ax2.legend(fontsize=7)
    fig.tight_layout()
    save_png(fig, path)


def chart_contact(rows, refs_by_view, scene, view, methods, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    items = [(m, get(rows, scene, view, m)) for m in methods]
    items = [(m, r) for m, r in items if r is not None]
    cols = len(items) + 1
    width = max(6.0, 1.5 * cols + 0.6)
    fig = plt.figure(figsize=(width, 3.9))
    grid = fig.add_gridspec(2, cols + 1, width_ratios=[1] * cols + [0.06], left=0.01, right=0.97,
                            top=0.80, bottom=0.02, wspace=0.06, hspace=0.32)
    vmax = 0.25
    ax = fig.add_subplot(grid[0, 0])
    ax.imshow(refs_by_view["linear-tau"])
    ax.set_title("reference\nlinear-tau", fontsize=6)
    ax = fig.add_subplot(grid[1, 0])
    ax.imshow(refs_by_view["vtk"])
    ax.set_title("reference, vtk model", fontsize=6)
    im = None
    for i, (m, r) in enumerate(items, start=1):
        img = np.load(r["image"])
        err = np.abs(img.astype(float) - refs_by_view[r["model"]].astype(float)).max(axis=2) / 255
        ax = fig.add_subplot(grid[0, i])
        ax.imshow(img)
        ax.set_title("%s\n%.0f ms, %.1f dB" % (m, 1e3 * r["median_s"], r["psnr_db"]), fontsize=6)
        ax = fig.add_subplot(grid[1, i])
        im = ax.imshow(err, cmap="magma", vmin=0, vmax=vmax)
        ax.set_title("|error| max %.2f" % r["max_err"], fontsize=6)
    for ax in fig.axes:
        ax.set_xticks([])
        ax.set_yticks([])
    if im is not None:
        cax = fig.add_subplot(grid[1, cols])
        fig.colorbar(im, cax=cax)
        cax.tick_params(labelsize=6)
    tets = items[0][1]["tetrahedra"] if items else 0
    fig.suptitle("%s / %s (%s tets, %dx%d)\nimage and per-pixel error (max over RGB, 0 to %.2f) "
                 "against the exact image of its opacity model" % (
                     scene, view, human(tets), items[0][1]["width"] if items else 0,
                     items[0][1]["height"] if items else 0, vmax), fontsize=8)
    save_png(fig, path)


# ---------------------------------------------------------------------------
# Verification (the smoke test)

def verify_outputs(out_dir, expect_methods):
    problems = []
    csv_path = os.path.join(out_dir, "results.csv")
    json_path = os.path.join(out_dir, "results.json")
    try:
        with open(csv_path) as f:
            rows = list(csv.DictReader(f))
        if not rows:
            problems.append("results.csv has no rows")
        for col in ("scene", "method", "median_s", "psnr_db", "first_frame_s", "mem_peak_mib",
                    "mem_from", "worker"):
            if rows and col not in rows[0]:
                problems.append("results.csv lacks column " + col)
        for r in rows:
            if r["status"] == "skipped":  # by the mode's rules, with the reason in notes
                continue
            if r["status"] != "ok":
                problems.append("row %s/%s/%s status %s" % (r["scene"], r["view"], r["method"],
                                                             r["status"]))
                continue
            for col in ("median_s", "psnr_db", "first_frame_s", "rmse", "mem_delta_mib"):
                try:
                    float(r[col])
                except ValueError:
                    problems.append("row %s: %s = '%s' is not a number" % (r["method"], col, r[col]))
        got = {r["method"] for r in rows}
        for m in expect_methods:
            if m not in got:
                problems.append("no row for method " + m)
    except OSError as e:
        problems.append("cannot read results.csv (%s)" % e)
    try:
        with open(json_path) as f:
            doc = json.load(f)
        for key in ("machine", "config", "rows", "targets"):
            if key not in doc:
                problems.append("results.json lacks '%s'" % key)
        pairs = doc.get("targets", {}).get("paired", [])
        if not pairs:
            problems.append("results.json has no interleaved pair")
        for p in pairs:
            # On one window the method not measured is hidden; had its mapper run, the
            # interleaved times would include it.
            if p.get("one_window") and p.get("hidden_mapper_idle") is not True:
                problems.append("pair %s/%s: the hidden volume's mapper ran" % (p["a"], p["b"]))
    except (OSError, ValueError) as e:
        problems.append("results.json unreadable (%s)" % e)
    pngs = [p for p in os.listdir(out_dir) if p.endswith(".png")] if os.path.isdir(out_dir) else []
    for want in ("pareto.png",):
        if want not in pngs:
            problems.append("no " + want)
    if not any(p.startswith("contact-") for p in pngs):
        problems.append("no contact sheet")
    for p in pngs:
        with open(os.path.join(out_dir, p), "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                problems.append(p + " is not a PNG")
        if os.path.getsize(os.path.join(out_dir, p)) > 300_000:
            problems.append(p + " is over 300 KB")
    for d in (os.path.join(out_dir, "scenes"),):
        found = False
        for root, _, files in os.walk(d):
            if "tf.json" in files and "camera.json" in files:
                found = True
                for name in ("tf.json", "camera.json"):
                    with open(os.path.join(root, name)) as f:
                        json.load(f)
        if not found:
            problems.append("no scenes/*/*/tf.json + camera.json")
    return problems


# ---------------------------------------------------------------------------

def find_package(build_dir):
    cands = []
    if build_dir:
        cands.append(os.path.join(build_dir, "lib", "python3", "site-packages"))
    cands += [os.path.join(REPO, b, "lib", "python3", "site-packages") for b in ("build-bench", "build")]
    try:
        import projectedtetra  # noqa: F401
        return os.path.dirname(os.path.dirname(os.path.abspath(projectedtetra.__file__)))
    except ImportError:
        pass
    for c in cands:
        if os.path.isdir(os.path.join(c, "projectedtetra")):
            sys.path.insert(0, c)
            return c
    sys.exit("ptbench: cannot import projectedtetra; set PYTHONPATH to the build's "
             "lib/python3/site-packages or pass --build-dir")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--full", action="store_true", help="every scene and view, 512x512, 20 frames, "
                    "scaling to 5M tetrahedra")
    ap.add_argument("--tiny", action="store_true", help="smoke test: one scene, 2 methods, 3 frames, 64x64")
    ap.add_argument("--output-dir", default=os.path.join(HERE, "results"))
    ap.add_argument("--cache-dir", default=None, help="default: <build>/ptbench-cache or /tmp")
    ap.add_argument("--data", default=os.environ.get("PT_DATA_DIR",
                                                     os.path.join(os.path.dirname(REPO), "shared", "data")))
    ap.add_argument("--build-dir", default=None, help="build tree with lib/python3/site-packages")
    ap.add_argument("--size", type=int, help="image width = height")
    ap.add_argument("--frames", type=int, help="orbit frames after the first")
    ap.add_argument("--max-orbit-seconds", type=float,
                    help="stop a method's orbit after this long (at least %d frames)" % MIN_ORBIT_FRAMES)
    ap.add_argument("--methods", help="comma-separated subset of: " + ", ".join(METHODS))
    ap.add_argument("--scenes", help="comma-separated scenes, each optionally scene:view+view")
    ap.add_argument("--scaling", help="comma-separated tetrahedra counts of the scaling series")
    ap.add_argument("--no-scaling", action="store_true")
    ap.add_argument("--separate-nodes", action="store_true",
                    help="keep colour and opacity nodes apart in tf.json (shows VTK's integrators "
                    "reading opacity at the colour nodes only; see merge_nodes)")
    ap.add_argument("--separate-processes", action="store_true",
                    help="one worker process and window per scene, view and method (the old "
                    "design), and the target pairs on two windows; default: one worker per scene "
                    "and view renders every method in turn on one window")
    ap.add_argument("--no-memory-processes", action="store_true",
                    help="skip the short worker per method (setup, first frame, one orbit frame) "
                    "that gives the memory columns; they then come from the shared worker "
                    "(mem_from says which)")
    ap.add_argument("--no-skip", action="store_true",
                    help="run what the mode skips (ZSweep above its size limit or from inside), "
                    "with the mode's timeouts")
    ap.add_argument("--timeout", type=float,
                    help="seconds one method may take on one view before its worker is killed "
                    "(default: the mode's)")
    ap.add_argument("--verify", action="store_true", help="check the outputs after the run")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    args = ap.parse_args()

    pkg = find_package(args.build_dir)
    if args.worker:
        sys.exit(run_worker(args.worker))

    if not os.environ.get("DISPLAY"):
        if shutil.which("xvfb-run") and not os.environ.get("PTBENCH_NO_XVFB"):
            env = dict(os.environ, PTBENCH_NO_XVFB="1")
            os.execvpe(XVFB[0], XVFB + [sys.executable] + sys.argv, env)
        sys.exit("ptbench: no DISPLAY; run under xvfb-run -a -s \"-screen 0 1280x1024x24 -noreset\"")

    cfg = mode_config(args)
    mode = "tiny" if args.tiny else "full" if args.full else "quick"
    out_dir = os.path.abspath(args.output_dir)
    suffix = os.path.join("lib", "python3", "site-packages")
    if args.cache_dir:
        cache = os.path.abspath(args.cache_dir)
    elif pkg.endswith(suffix):  # the build tree the package came from
        cache = os.path.join(pkg[:-len(suffix)], "ptbench-cache")
    else:
        cache = os.path.join(tempfile.gettempdir(), "ptbench-cache")
    image_dir = os.path.join(cache, "images-%s-%d" % (mode, cfg["size"]))
    for d in (out_dir, cache, image_dir):
        os.makedirs(d, exist_ok=True)
    env = dict(os.environ)
    env["PYTHONPATH"] = pkg + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")

    started = time.time()
    backend, threads, _ = setup_vtk()
    stamp = build_stamp()
    machine = machine_description()
    load_start = os.getloadavg()
    log("ptbench %s mode: %dx%d, %d orbit frames (Azimuth 1 deg/frame), output %s, cache %s"
        % (mode, cfg["size"], cfg["size"], cfg["frames"], out_dir, cache))
    log("machine: %s, %d cores, %s; load average %.2f %.2f %.2f at start"
        % (machine["cpu"], machine["cores"], machine["memory"], *load_start))
    log("vtkSMPTools backend %s (%d threads) in this process and every worker: our CPU stages "
        "(sort, classify+decompose) and the reference use every core" % (backend, threads))

    # Scenes
    scenes = []
    skipped = []
    for name, views in cfg["scenes"]:
        s = prepare_scene(name, views, args.data, cache, not args.separate_nodes)
        if s is None:
            skipped.append(name)
            log("skip %s: %s not found in %s (set PT_DATA_DIR or --data)"
                % (name, [r[1] for r in REAL if r[0] == name][0], args.data))
            continue
        scenes.append(s)
    for n in cfg["scaling"]:
        s = prepare_scene("star-%s" % human(n), ["paper"], args.data, cache,
                          not args.separate_nodes)
        s["scaling_target"] = n
        if any(x["name"] == s["name"] for x in scenes):
            continue
        scenes.append(s)
    for s in scenes:
        write_scene_files(s, out_dir, cfg["size"])

    rows = []
    paired_rows = []
    gl = None
    separate = args.separate_processes
    for s in scenes:
        views = list(s["views"])
        methods = cfg["scaling_methods"] if s["name"].startswith("star-") and not args.tiny \
            else cfg["methods"]
        refs = {}
        for v in views:
            refs[v] = {}
            for model in ("linear-tau", "vtk"):
                refs[v][model], dt = reference_image(s, v, model, cfg["size"], cache)
                if dt:
                    log("  reference %s/%s %s: %.2f s" % (s["name"], v, model, dt))
        log("%s: %d tetrahedra, views %s" % (s["name"], s["tets"], ", ".join(views)))
        by_key = {}
        for v in views:
            run, timeouts = [], {}
            for m in methods:
                why = skip_reason(cfg, mode, s, m, v)
                if why:
                    row = summarize_view(s, v, m, cfg, None, "skipped", os.getloadavg()[0], refs[v])
                    row["notes"] = why
                    by_key[(m, v)] = row
                    log("  %-17s %-10s skipped: %s" % (m, v, row["notes"]))
                    continue
                run.append(m)
                timeouts[m] = cfg.get("view_timeout", {}).get((m, v), cfg["timeout"])

            def on_result(m, outcome, v=v):
                info = outcome["info"]
                load = outcome["load1"] if outcome["load1"] is not None else os.getloadavg()[0]
                row = summarize_view(s, v, m, cfg, info, outcome["status"], load, refs[v])
                row["worker_wall_s"] = outcome["wall_s"]
                row["worker"] = outcome["worker"]
                if info and info.get("mem_peak_mib") is not None:
                    if separate:
                        row["mem_from"] = "own process"
                    elif info["position"] == 1:
                        # Nothing ran before it in that worker: what its own process would see.
                        row["mem_from"] = "shared process, method 1 (first: as its own)"
                    else:  # replaced below by the method's own process where that runs
                        row["mem_from"] = "shared process, method %d" % info["position"]
                    if not separate:
                        row["mem_shared_peak_mib"] = info["mem_peak_mib"]
                        row["mem_shared_delta_mib"] = info["mem_delta_mib"]
                        row["mem_shared_rss_before_mib"] = info["rss_before_mib"]
                by_key[(m, v)] = row
                log_row(row)

            # Shared: one worker for the view, every method in turn on its window; a crash or a
            # timeout costs only that method (the rest go on in a new worker).
            _, g = run_workers(s, v, run, cfg, cache, env, image_dir, timeouts, separate=separate,
                               report_gl=gl is None, on_result=on_result)
            gl = gl or g
            if cfg["memory_processes"] and not separate:
                # A memory worker for every method that ran but the first of a shared worker
                # (nothing ran before it there).
                ok = [m for m in run if by_key[(m, v)].get("median_s") is not None
                      and by_key[(m, v)].get("position") != 1]
                mem, _ = run_workers(s, v, ok, cfg, cache, env, image_dir, timeouts, separate=True,
                                     memory_only=True) if ok else ({}, None)
                parts = []
                for m in ok:
                    o = mem.get(m)
                    row = by_key[(m, v)]
                    if o and o["info"] and o["info"].get("mem_peak_mib") is not None:
                        row["mem_peak_mib"] = o["info"]["mem_peak_mib"]
                        row["mem_delta_mib"] = o["info"]["mem_delta_mib"]
                        row["mem_from"] = "own process"
                        parts.append("%s %+.0f (shared %+.0f)" % (m, row["mem_delta_mib"],
                                                                  row["mem_shared_delta_mib"]))
                    else:
                        row["notes"] = "; ".join(x for x in (row.get("notes"), (
                            "memory from the shared process: its own process %s"
                            % (o["status"] if o else "gave no result"))) if x)
                        parts.append("%s %s" % (m, o["status"] if o else "no result"))
                if parts:
                    log("  memory, own processes, %s, MiB over the loaded mesh: %s"
                        % (v, ", ".join(parts)))
        for m in methods:
            for v in views:
                rows.append(by_key[(m, v)])
        s["refs"] = refs
        # The targets' pairs, interleaved on one window (see run_paired).
        pairs = []
        if "vtk-pt" in methods and "exact-centroid" in methods \
                and not s["name"].startswith("star-") or args.tiny:
            pairs.append(("exact-centroid", "vtk-pt"))
        if "vtk-pt" in methods and "classic-centroid" in methods and s["name"].startswith("star-") \
                and 2.5e5 <= s["tets"] <= 1e6 and not args.tiny:
            pairs.append(("classic-centroid", "vtk-pt"))
        for a, b in pairs:
            if args.tiny:
                a = "classic-centroid"
            for v in views:
                result, status, load = run_pair(s, v, a, b, cfg, cache, env, image_dir,
                                                one_window=not separate)
                if not result:
                    log("  paired %s / %s %s: %s" % (a, b, v, status))
                    continue
                ta, tb = (sorted(result["paired"][x]) for x in (a, b))
                p = dict(scene=s["name"], view=v, tetrahedra=s["tets"], a=a, b=b, frames=len(ta),
                         a_median_s=ta[len(ta) // 2], b_median_s=tb[len(tb) // 2], load1=load,
                         one_window=result["one_window"],
                         hidden_mapper_idle=result.get("hidden_mapper_idle"),
                         toggle_ratio=result.get("toggle_ratio"),
                         toggle_hidden_s=result.get("toggle_hidden_s"),
                         toggle_removed_s=result.get("toggle_removed_s"))
                p["ratio_a_over_b"] = p["a_median_s"] / p["b_median_s"]
                paired_rows.append(p)
                toggle = ""
                if p["toggle_ratio"] is not None:
                    toggle = "; %s hidden / removed %.2fx, hidden mapper %s" % (
                        b, p["toggle_ratio"], "idle" if p["hidden_mapper_idle"] else "RAN")
                log("  paired %s / %s %-10s %d frames each, ABBA on %s: %.1f / %.1f ms = %.2fx, "
                    "load %.1f%s" % (a, b, v, len(ta), "one window" if p["one_window"] else
                                     "two windows", 1e3 * p["a_median_s"], 1e3 * p["b_median_s"],
                                     p["ratio_a_over_b"], load, toggle))

    load_end = os.getloadavg()
    rebuilt = [p for (p, t), (_, t2) in zip(stamp, build_stamp()) if t != t2]
    if rebuilt:
        log("WARNING: %s changed during the run (a rebuild): the rows mix two builds"
            % ", ".join(os.path.basename(p) for p in rebuilt))
    targets = compute_targets(rows, paired_rows)
    machine.update(gl=gl, smp_backend=backend, smp_threads=threads,
                   load_average_start=list(load_start), load_average_end=list(load_end))
    cmd = "xvfb-run -a -s \"-screen 0 1280x1024x24 -noreset\" /usr/bin/python3 " \
          "Testing/Benchmark/ptbench.py" + (" --full" if args.full else " --tiny" if args.tiny else "")
    elapsed = time.time() - started

    # Outputs
    write_csv(rows, os.path.join(out_dir, "results.csv"))
    charts = []
    chart_pareto(rows, cfg["methods"], os.path.join(out_dir, "pareto.png"))
    charts.append("pareto.png")
    if any(r["series"] == "scaling" for r in rows) and not args.tiny:
        chart_scaling(rows, cfg["methods"], os.path.join(out_dir, "scaling.png"))
        charts.append("scaling.png")
    # Contact sheets: the hardest scene-views (lowest median PSNR over the methods)
    cand = {}
    for r in rows:
        if r.get("psnr_db") is not None and (r["series"] == "scenes" or args.tiny):
            cand.setdefault((r["scene"], r["view"]), []).append(r["psnr_db"])
    hardest = sorted(cand, key=lambda k: sorted(cand[k])[len(cand[k]) // 2])[:cfg["hardest"]]
    for p in os.listdir(out_dir):
        if p.startswith("contact-") and p.endswith(".png"):
            os.remove(os.path.join(out_dir, p))
    for sname, v in hardest:
        s = next(x for x in scenes if x["name"] == sname)
        name = "contact-%s-%s.png" % (sname, v)
        chart_contact(rows, s["refs"][v], sname, v, cfg["methods"], os.path.join(out_dir, name))
        charts.append(name)
    summary = []
    summary.append("ptbench %s mode, %dx%d, %d orbit frames; %s" % (
        mode, cfg["size"], cfg["size"], cfg["frames"], time.strftime("%Y-%m-%d %H:%M")))
    summary.append("")
    summary.append("Machine: %s, %d cores, %s; %s; vtkSMPTools %s (%d threads). Load "
                   "average %.2f at start, %.2f at end (other jobs share the machine). Run took "
                   "%.0f s. Source: %s." % (
                       machine["cpu"], machine["cores"], machine["memory"],
                       "; ".join(" ".join(g.split()) for g in (gl or ["OpenGL ?"])), backend,
                       threads, load_start[0], load_end[0], elapsed, machine["source"] or "?"))
    summary.append("")
    summary.append(design_text(separate, cfg["memory_processes"]))
    summary.append("")
    summary.append("Median time per orbit frame / PSNR of the first frame against the exact "
                   "image (linear-tau model; vtk-resample128 against VTK's model):")
    summary.append("")
    summary.append(headline_table(rows, cfg["methods"]))
    st = scaling_table(rows, cfg["methods"])
    if st:
        summary.append("")
        summary.append("Scaling (binary star, built-in transfer function and camera), median time "
                       "per frame:")
        summary.append("")
        summary.append(st)
    ours = [r for r in rows if r.get("psnr_vtk_model_db") is not None and r["series"] == "scenes"]
    if ours:
        summary.append("")
        summary.append("Our methods under both opacity models (PSNR dB, linear-tau / vtk):")
        summary.append("")
        summary.append("| scene/view | " + " | ".join(m for m in cfg["methods"]
                                                      if METHODS[m]["family"] == "ours") + " |")
        summary.append("|---|" + "---:|" * sum(METHODS[m]["family"] == "ours" for m in cfg["methods"]))
        order = []
        for r in ours:
            if (r["scene"], r["view"]) not in order:
                order.append((r["scene"], r["view"]))
        for s, v in order:
            cells = []
            for m in cfg["methods"]:
                if METHODS[m]["family"] != "ours":
                    continue
                r = get(rows, s, v, m)
                cells.append("%.1f / %.1f" % (r["psnr_db"], r["psnr_vtk_model_db"])
                             if r and r.get("psnr_vtk_model_db") is not None else "-")
            summary.append("| %s/%s | %s |" % (s, v, " | ".join(cells)))
    tt = targets_text(targets)
    if tt:
        summary.append("")
        summary.append(tt)
    if skipped:
        summary.append("")
        summary.append("Skipped (data absent): " + ", ".join(skipped))
    if rebuilt:
        summary.append("")
        summary.append("WARNING: the build changed during the run (%s): rows mix two builds."
                       % ", ".join(os.path.basename(p) for p in rebuilt))
    machine["rebuilt_during_run"] = [os.path.basename(p) for p in rebuilt]
    summary.append("")
    summary.append("Charts: " + ", ".join(charts))
    summary.append("")
    summary.append("Regenerate: " + cmd)
    text = "\n".join(summary) + "\n"
    with open(os.path.join(out_dir, "summary.md"), "w") as f:
        f.write(text)
    doc = dict(machine=machine, mode=mode, command=cmd, elapsed_s=elapsed,
               config=dict(size=cfg["size"], frames=cfg["frames"], max_orbit_s=cfg["max_orbit_s"],
                           methods={m: METHODS[m] for m in cfg["methods"]},
                           scenes=[dict(name=s["name"], tetrahedra=s["tets"], points=s["points"],
                                        source=s["source"], views=list(s["views"]))
                                   for s in scenes], skipped=skipped,
                           opacity_models="VTK's unstructured mappers and ours: linear-tau; "
                                          "vtk-resample128: vtk",
                           processes=design_text(separate, cfg["memory_processes"])),
               rows=[{k: v for k, v in r.items() if k != "image"} for r in rows],
               targets=targets, charts=charts)
    with open(os.path.join(out_dir, "results.json"), "w") as f:
        json.dump(clean(doc), f, indent=1)
    log("")
    log(text)
    if args.verify:
        problems = verify_outputs(out_dir, cfg["methods"])
        if problems:
            log("VERIFY FAILED:\n  " + "\n  ".join(problems))
            return 1
        log("verify: CSV, JSON, PNG and scene files are well formed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
