"""ptbench: the methods compared (ours and VTK's), the mapper each is rendered with, and the
modes (quick, --full, --tiny) that choose methods, scenes, sizes and frames."""
import sys
import time

from ptbench_scenes import MADE, REAL, VIEWS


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
    # Shading (vtkPTVolumeMapper::SetShade, SHADING's coefficients, the window's headlight):
    # its cost against the plain volume's, on the built-in scene only (scenes), compared with
    # the reference shaded the same way (compared_model's "+shade").
    "classic-shaded": dict(family="ours", method="classic", order="auto", shade=True,
                           scenes=("builtin",), label="classic, shaded (headlight)"),
    "exact-shaded": dict(family="ours", method="exact", order="auto", shade=True,
                         scenes=("builtin",), label="exact, shaded (headlight)"),
    "vtk-pt": dict(family="vtk", label="vtkOpenGLProjectedTetrahedraMapper"),
    "vtk-zsweep": dict(family="vtk", label="vtkUnstructuredGridVolumeZSweepMapper"),
    "vtk-bunyk": dict(family="vtk", label="vtkUnstructuredGridVolumeRayCastMapper (default integrator)"),
    "vtk-bunyk-linear": dict(family="vtk",
                             label="vtkUnstructuredGridVolumeRayCastMapper + LinearRayIntegrator"),
    "vtk-resample128": dict(family="vtk", label="vtkResampleToImage 128^3 + vtkSmartVolumeMapper"),
}


# VTK's unstructured mappers compute the linear-tau model (README.md, "the exact image");
# the image-data ray caster behind vtkSmartVolumeMapper computes VTK's model.
def compared_model(method):
    model = "vtk" if method == "vtk-resample128" else "linear-tau"
    return model + ("+shade" if METHODS[method].get("shade") else "")


# The shaded methods' lighting (vtkVolumeProperty's Ambient, Diffuse, Specular, SpecularPower).
SHADING = dict(ambient=0.2, diffuse=0.7, specular=0.3, specular_power=20.0)


def runs_on(method, scene_name):
    """Whether the method is measured on the scene (the shaded ones on one scene only)."""
    return scene_name in METHODS[method].get("scenes", (scene_name,))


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
    # Non-convex meshes made from ../shared/data (ptbench_scenes.MADE): every method in one
    # window, frames interleaved with VTK PT (ptbench_workers.run_group), at nonconvex_size;
    # and a non-convex scaling series beside the binary stars, at the mode's size.
    if args.tiny:
        cfg.update(nonconvex=[], scaling_nc=[])
    else:
        cfg.update(nonconvex=[("isabel-ring", ["persp-open"]), ("casting-x8", ["persp-open"])]
                   + ([("fertility-x8", ["persp-open"])] if args.full else []),
                   nonconvex_size=512,
                   nonconvex_methods=["vtk-pt", "classic-auto", "exact-auto", "classic-mpvo",
                                      "classic-abuffer", "exact-mpvo", "exact-abuffer"],
                   nonconvex_models=("linear-tau",),
                   group_frames=20 if args.full else 8, group_max_s=300 if args.full else 120,
                   group_timeout=3600 if args.full else 900,
                   scaling_nc=["casting-x1", "fertility-x1", "casting-x8", "fertility-x8"],
                   scaling_nc_methods=["classic-auto", "exact-auto", "vtk-pt"])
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
        cfg["nonconvex"] = [(w.partition(":")[0], ["persp-open"]) for w in wanted
                            if w.partition(":")[0] in MADE]
        for w in wanted:
            name, _, views = w.partition(":")
            if name in MADE:
                continue
            default = ["paper"] if name == "builtin" or name.startswith("star") else ["persp-low"]
            views = views.split("+") if views else known.get(name, default)
            out.append((name, views))
        cfg["scenes"] = out
    if args.nonconvex_size:
        cfg["nonconvex_size"] = args.nonconvex_size
    if args.nonconvex_frames:
        cfg["group_frames"] = args.nonconvex_frames
    if args.no_scaling:
        cfg["scaling"] = []
        cfg["scaling_nc"] = []
    if args.scaling:
        cfg["scaling"] = [int(float(s)) for s in args.scaling.split(",") if s]
    if args.scaling_nc is not None:
        cfg["scaling_nc"] = [n for n in args.scaling_nc.split(",") if n]
    for n in cfg["scaling_nc"] + [n for n, _ in cfg["nonconvex"]]:
        if n not in MADE:
            sys.exit("ptbench: unknown non-convex scene '%s' (known: %s)" % (n, ", ".join(MADE)))
    for m in cfg["methods"]:
        if m not in METHODS:
            sys.exit("ptbench: unknown method '%s' (known: %s)" % (m, ", ".join(METHODS)))
    return cfg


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
        if m.get("shade"):
            mapper.SetShade(1)
            mapper.SetShadeAmbient(SHADING["ambient"])
            mapper.SetShadeDiffuse(SHADING["diffuse"])
            mapper.SetShadeSpecular(SHADING["specular"])
            mapper.SetShadeSpecularPower(SHADING["specular_power"])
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
