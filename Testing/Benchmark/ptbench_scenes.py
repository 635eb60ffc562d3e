"""ptbench: the scenes (the built-in scene, real meshes of ../shared/data, binary stars of a
given size), their transfer functions and cameras, the scene files written beside the
results (README.md, "Scene files"), and the exact reference images (cached as .npy).

Driver side: the worker processes only read the prepared meshes (read_vtu).
"""
import math
import os
import time

from ptbench_common import human, log, sha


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


# Non-convex meshes the benchmark makes from ../shared/data (ptbench_meshes; README.md,
# "Non-convex meshes"): name -> recipe. Each has one view of its own, "persp-open": a 30 degree
# perspective camera (azimuth, elevation from the +z view; dist_scale times the distance at
# which the bounding sphere fills the view) and a transfer function whose opacity nodes are
# fractions of the array's range, low enough to show the inside (unit: diag / unit_div).
# In the scaling series the same view is called "scaling" (rendered at the mode's size).
MADE = {
    "isabel-ring": dict(
        file="isabel_02.vti", array="velocityMag", recipe="threshold", range=[12.0, 1e9],
        note="Hurricane Isabel (TTK's isabel_02.vti, 125x125x25) tetrahedralized (5 per "
             "hexahedron), cells with velocityMag >= 12 on all 4 vertices: the winds around "
             "the eye and separate bands",
        azimuth=20, elevation=-50, dist_scale=0.7,
        opacity=[[0.0, 0.0], [0.05, 0.15], [0.3, 0.5], [1.0, 0.9]], unit_div=40.0),
    "casting-x8": dict(
        file="casting_tetgen.vtu", array="dist", recipe="subdivide", levels=1,
        note="TetGen casting (61k tets) split 1-to-8 at its edge midpoints",
        azimuth=30, elevation=20, dist_scale=0.85,
        opacity=[[0.0, 0.0], [0.1, 0.3], [0.4, 0.8], [1.0, 1.0]], unit_div=60.0),
    "fertility-x8": dict(
        file="fertility_ftetwild.vtu", array="dist", recipe="subdivide", levels=1,
        note="fTetWild fertility (147k tets, genus 4) split 1-to-8 at its edge midpoints",
        azimuth=30, elevation=20, dist_scale=0.85,
        opacity=[[0.0, 0.0], [0.1, 0.3], [0.4, 0.8], [1.0, 1.0]], unit_div=25.0),
    "casting-x1": dict(
        file="casting_tetgen.vtu", array="dist", recipe="subdivide", levels=0,
        note="TetGen casting as it is (the x8 recipe's input)",
        azimuth=30, elevation=20, dist_scale=0.85,
        opacity=[[0.0, 0.0], [0.1, 0.3], [0.4, 0.8], [1.0, 1.0]], unit_div=60.0),
    "fertility-x1": dict(
        file="fertility_ftetwild.vtu", array="dist", recipe="subdivide", levels=0,
        note="fTetWild fertility as it is (the x8 recipe's input)",
        azimuth=30, elevation=20, dist_scale=0.85,
        opacity=[[0.0, 0.0], [0.1, 0.3], [0.4, 0.8], [1.0, 1.0]], unit_div=25.0),
}
OPEN_VIEWS = ("persp-open", "scaling")


def recipe_text(name):
    """One line: how the mesh is made (README.md, scene.json)."""
    r = MADE[name]
    if r["recipe"] == "threshold":
        hi = "" if r["range"][1] >= 1e9 else " and <= %g" % r["range"][1]
        how = ("vtkPTTetrahedralize, then vtkThreshold (point array %s, all 4 vertices >= %g%s), "
               "unused points removed" % (r["array"], r["range"][0], hi))
    elif r["levels"]:
        how = ("1-to-8 midpoint subdivision x%d (ptbench_meshes.subdivide_arrays), point array %s "
               "interpolated linearly" % (r["levels"], r["array"]))
    else:
        how = "as it is, point array %s" % r["array"]
    return "%s: %s" % (r["file"], how)


def made_mesh(name, src):
    """The recipe's mesh (one point array 'scalar'), made now."""
    from projectedtetra.scene import read_dataset, tetrahedra
    import ptbench_meshes
    r = MADE[name]
    tets = tetrahedra(read_dataset(src))
    if r["recipe"] == "threshold":
        return ptbench_meshes.thresholded(tets, r["array"], *r["range"])
    return ptbench_meshes.subdivided(tets, r["array"], r["levels"])


def open_view(mesh, recipe, lo, hi, diag):
    """The recipe's "persp-open" view: (tf, camera dict)."""
    import numpy as np
    from projectedtetra.scene import camera_to_dict
    from vtkmodules.vtkRenderingCore import vtkCamera
    tf = generic_tf(lo, hi, diag, "low")
    r = (hi - lo) or 1.0
    tf["opacity"] = [[float(lo + f * r), float(a)] for f, a in recipe["opacity"]]
    tf["unit_distance"] = float(diag / recipe["unit_div"])
    b = mesh.GetBounds()
    c = np.array([(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2])
    radius = 0.5 * diag or 1.0
    angle = 30.0
    dist = recipe["dist_scale"] * radius / math.sin(math.radians(angle / 2))
    cam = vtkCamera()
    cam.SetFocalPoint(*c)
    cam.SetPosition(*(c + [0, 0, dist]))
    cam.SetViewUp(0, 1, 0)
    cam.Azimuth(recipe["azimuth"])
    cam.Elevation(recipe["elevation"])
    cam.OrthogonalizeViewUp()
    cam.SetViewAngle(angle)
    cam.SetParallelProjection(0)
    # The bounding sphere, so that the orbit never clips (the eye stays outside it).
    cam.SetClippingRange(max(1e-3 * dist, dist - 1.05 * radius), dist + 1.05 * radius)
    return tf, camera_to_dict(cam)


# Binary star grids (nodes) for the scaling series: 5 tets per cell.
def star_dims(target):
    best = None
    for a in range(4, 400):
        c = max(1, round(a * 14 / 32))
        n = 5 * a * a * c
        if best is None or abs(n - target) < abs(best[1] - target):
            best = ((a + 1, a + 1, c + 1), n)
    return best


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
    from projectedtetra.scene import camera_to_dict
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
    from projectedtetra.scene import camera_to_dict, read_dataset, tetrahedra, tf_from_property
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
    elif name in MADE:
        recipe = MADE[name]
        file, array = recipe["file"], recipe["array"]
        src = os.path.join(data_dir, file) if data_dir else ""
        if not data_dir or not os.path.exists(src):
            return None
        source = "%s made by the benchmark: %s (%s)" % (name, recipe_text(name), recipe["note"])
        st = os.stat(src)
        key = sha(src, st.st_size, st.st_mtime, {k: recipe[k] for k in
                                                  ("array", "recipe", "range", "levels")
                                                  if k in recipe}, "made-1")
        path = os.path.join(cache, "%s-%s.vtu" % (name, key))
        if not os.path.exists(path):
            t = time.perf_counter()
            write_vtu(made_mesh(name, src), path)
            log("  made %s in %.1f s: %s" % (name, time.perf_counter() - t, recipe_text(name)))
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
            write_vtu(single_scalar_mesh(tetrahedra(read_dataset(src)), array), path)
    mesh = read_vtu(path)
    lo, hi = mesh.GetPointData().GetScalars().GetRange()
    b = mesh.GetBounds()
    diag = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
    scene = dict(name=name, mesh_path=path, tets=mesh.GetNumberOfCells(),
                 points=mesh.GetNumberOfPoints(), source=source, data_file=file,
                 array=array, range=[lo, hi], views={})
    if name in MADE:
        scene["convexity"] = cached_convexity(mesh, path)
    generic = [v for v in views if v != "paper" and v not in OPEN_VIEWS]
    cams = make_cameras(mesh, generic)
    for view in views:
        if view in OPEN_VIEWS:
            if name not in MADE:
                raise SystemExit("ptbench: view %s is only for the made scenes (%s)"
                                 % (view, ", ".join(MADE)))
            tf, camera = open_view(mesh, MADE[name], lo, hi, diag)
        elif view == "paper":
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


def cached_convexity(mesh, path):
    """ptbench_meshes.convexity of the cached mesh, itself cached beside it (.json)."""
    import json
    import ptbench_meshes
    jpath = path[:-4] + "-convexity.json"
    if os.path.exists(jpath):
        with open(jpath) as f:
            return json.load(f)
    c = ptbench_meshes.convexity(mesh)
    with open(jpath, "w") as f:
        json.dump(c, f)
    return c


def write_scene_files(scene, out_dir, size):
    """scenes/<scene>/<view>/: tf.json, camera.json and scene.json (where the scene comes from,
    and the ptrender command that renders it)."""
    from projectedtetra.scene import write_json
    for view, v in scene["views"].items():
        d = os.path.join(out_dir, "scenes", scene["name"], view)
        os.makedirs(d, exist_ok=True)
        write_json(os.path.join(d, "tf.json"), v["tf"])
        write_json(os.path.join(d, "camera.json"), v["camera"])
        info = {"scene": scene["name"], "view": view, "tetrahedra": scene["tets"],
                "source": scene["source"], "data_file": scene["data_file"],
                "point_array": scene["array"], "size": [size, size],
                "ptrender": ptrender_command(scene, view, size)}
        if scene["name"] in MADE:
            info["recipe"] = recipe_text(scene["name"])
            info["mesh_file"] = "<cache>/" + os.path.basename(scene["mesh_path"])
            info["convexity"] = scene.get("convexity")
        write_json(os.path.join(d, "scene.json"), info)


def ptrender_command(scene, view, size):
    d = "Testing/Benchmark/results/scenes/%s/%s" % (scene["name"], view)
    if scene["data_file"] and scene["name"] not in MADE:
        inp = "--input ../shared/data/%s --scalar %s " % (scene["data_file"], scene["array"])
    elif scene["name"] == "builtin":
        inp = ""
    else:
        inp = "--input <cache>/%s " % os.path.basename(scene["mesh_path"])
    return ("build-bench/bin/ptrender %s--tf %s/tf.json --camera %s/camera.json --size %d %d "
            "--method exact --output out.png" % (inp, d, d, size, size))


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
    from projectedtetra.compare import to_8bit
    from projectedtetra.images import reference_rgba
    from projectedtetra.scene import camera_from_dict, property_from_tf
    mesh = read_vtu(scene["mesh_path"])
    ref = pt.vtkPTReferenceRenderer()
    ref.SetInputData(mesh)
    prop = property_from_tf(v["tf"])
    if model.endswith("+shade"):
        # The shaded methods' lighting, the headlight their window creates (SetLights: none).
        from ptbench_methods import SHADING
        prop.ShadeOn()
        prop.SetAmbient(SHADING["ambient"])
        prop.SetDiffuse(SHADING["diffuse"])
        prop.SetSpecular(SHADING["specular"])
        prop.SetSpecularPower(SHADING["specular_power"])
    ref.SetVolumeProperty(prop)
    ref.SetOpacityModel(1 if model.startswith("linear-tau") else 0)
    camera = camera_from_dict(v["camera"])
    ref.SetCamera(camera)
    ref.SetSize(size, size)
    ref.SetBackground(v["tf"]["background"])
    t = time.perf_counter()
    if not ref.Render():
        raise RuntimeError("reference failed for %s/%s" % (scene["name"], view))
    elapsed = time.perf_counter() - t
    img = to_8bit(reference_rgba(ref)[..., :3])
    np.save(path, img)
    return img, elapsed


def prepare_scenes(cfg, data_dir, cache, out_dir, merge=True):
    """The mode's scenes and its scaling series, prepared (meshes cached) and their scene files
    written; -> (scenes, names of the scenes skipped because their data file is absent)."""
    scenes = []
    skipped = []
    for name, views in cfg["scenes"]:
        s = prepare_scene(name, views, data_dir, cache, merge)
        if s is None:
            skipped.append(name)
            log("skip %s: %s not found in %s (set PT_DATA_DIR or --data)"
                % (name, [r[1] for r in REAL if r[0] == name][0], data_dir))
            continue
        scenes.append(s)
    for n in cfg["scaling"]:
        s = prepare_scene("star-%s" % human(n), ["paper"], data_dir, cache, merge)
        s["scaling_target"] = n
        if any(x["name"] == s["name"] for x in scenes):
            continue
        scenes.append(s)
    for name, views in cfg.get("nonconvex", []):
        s = prepare_scene(name, views, data_dir, cache, merge)
        if s is None:
            skipped.append(name)
            log("skip %s: %s not found in %s (set PT_DATA_DIR or --data)"
                % (name, MADE[name]["file"], data_dir))
            continue
        s.update(series="nonconvex", group=True, size=cfg["nonconvex_size"])
        scenes.append(s)
    for name in cfg.get("scaling_nc", []):
        s = prepare_scene(name, ["scaling"], data_dir, cache, merge)
        if s is None:
            skipped.append(name)
            log("skip %s: %s not found in %s" % (name, MADE[name]["file"], data_dir))
            continue
        s.update(series="scaling-nc")
        scenes.append(s)
    for s in scenes:
        write_scene_files(s, out_dir, s.get("size", cfg["size"]))
        if s.get("convexity"):
            c = s["convexity"]
            log("%s/%s: %d tetrahedra, %s (vtkPTMPVOSort: %d components, %d reflex boundary "
                "edges)" % (s["name"], "+".join(s["views"]), s["tets"],
                            "convex" if c["convex"] else "NOT convex", c["components"],
                            c["reflex_edges"]))
    return scenes, skipped
