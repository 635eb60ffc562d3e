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

The parts: ptbench_methods (the methods, their mappers, the modes), ptbench_scenes
(scenes, scene files, reference images), ptbench_workers (the worker process),
ptbench_measurement (running the workers, rows), ptbench_report (CSV, summary.md,
results.json, --verify), ptbench_charts (PNG charts), ptbench_common.
"""
import argparse
import os
import shutil
import sys
import tempfile
import time

from ptbench_charts import write_charts
from ptbench_common import HERE, REPO, log
from ptbench_measurement import measure_scenes
from ptbench_methods import METHODS, MIN_ORBIT_FRAMES, mode_config
from ptbench_report import (build_stamp, compute_targets, machine_description, run_command,
                            summary_text, verify_outputs, write_csv, write_results_json)
from ptbench_scenes import prepare_scenes
from ptbench_workers import run_worker, setup_vtk

XVFB = ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24 -noreset"]


def parse_args():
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
    ap.add_argument("--no-scaling", action="store_true", help="neither scaling series")
    ap.add_argument("--scaling-nc", help="comma-separated made scenes of the non-convex scaling "
                    "series (default: casting-x1,fertility-x1,casting-x8,fertility-x8; '' none)")
    ap.add_argument("--nonconvex-size", type=int, help="image size of the non-convex scenes "
                    "(default 512)")
    ap.add_argument("--nonconvex-frames", type=int, help="interleaved orbit steps on the "
                    "non-convex scenes (default 8 quick, 20 full)")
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
    return ap.parse_args()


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


def rerun_under_xvfb():
    """Without a DISPLAY: the same command under xvfb-run (once), or exit saying what to do."""
    if os.environ.get("DISPLAY"):
        return
    if shutil.which("xvfb-run") and not os.environ.get("PTBENCH_NO_XVFB"):
        env = dict(os.environ, PTBENCH_NO_XVFB="1")
        os.execvpe(XVFB[0], XVFB + [sys.executable] + sys.argv, env)
    sys.exit("ptbench: no DISPLAY; run under xvfb-run -a -s \"-screen 0 1280x1024x24 -noreset\"")


def folders(args, mode, cfg, pkg):
    """(output, cache, image folder), made. The cache defaults to the build tree the package
    came from (<build>/ptbench-cache), else the system's temporary folder."""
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
    return out_dir, cache, image_dir


def main():
    args = parse_args()
    pkg = find_package(args.build_dir)
    if args.worker:
        sys.exit(run_worker(args.worker))
    rerun_under_xvfb()

    cfg = mode_config(args)
    mode = "tiny" if args.tiny else "full" if args.full else "quick"
    out_dir, cache, image_dir = folders(args, mode, cfg, pkg)
    env = dict(os.environ)
    env["PYTHONPATH"] = pkg + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")

    # The run: the machine, the build, the load.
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

    # Scenes, then every method on every scene and view, then the targets' pairs.
    scenes, skipped = prepare_scenes(cfg, args.data, cache, out_dir, not args.separate_nodes)
    run = dict(cache=cache, env=env, image_dir=image_dir, separate=args.separate_processes,
               gl=None)
    rows, paired_rows = measure_scenes(scenes, cfg, mode, args.tiny, run)

    load_end = os.getloadavg()
    rebuilt = [p for (p, t), (_, t2) in zip(stamp, build_stamp()) if t != t2]
    if rebuilt:
        log("WARNING: %s changed during the run (a rebuild): the rows mix two builds"
            % ", ".join(os.path.basename(p) for p in rebuilt))
    targets = compute_targets(rows, paired_rows)
    machine.update(gl=run["gl"], smp_backend=backend, smp_threads=threads,
                   load_average_start=list(load_start), load_average_end=list(load_end))
    machine["rebuilt_during_run"] = [os.path.basename(p) for p in rebuilt]
    run.update(mode=mode, machine=machine, backend=backend, threads=threads,
               load_start=load_start, load_end=load_end, elapsed=time.time() - started,
               skipped=skipped, rebuilt=rebuilt, command=run_command(args))

    # Outputs.
    write_csv(rows, os.path.join(out_dir, "results.csv"))
    charts = write_charts(rows, scenes, cfg, out_dir, args.tiny)
    text = summary_text(run, cfg, rows, targets, charts)
    with open(os.path.join(out_dir, "summary.md"), "w") as f:
        f.write(text)
    write_results_json(os.path.join(out_dir, "results.json"), run, cfg, scenes, rows, targets,
                       charts)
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
