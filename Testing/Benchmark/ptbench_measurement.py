"""ptbench: the driver's side of the measurements. Starts the workers (ptbench_workers), follows
their result files, restarts after a crash or a timeout, runs the memory workers and the
interleaved pairs, and turns each method's measurements into a row of results.csv with its
error against the reference.
"""
import json
import os
import subprocess
import sys
import tempfile
import time

from ptbench_common import HERE, human, log, percentile
from ptbench_methods import METHODS, MIN_ORBIT_FRAMES, compared_model, runs_on
from ptbench_scenes import reference_image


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
    proc = subprocess.Popen([sys.executable, os.path.join(HERE, "ptbench.py"), "--worker", spec_path],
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


def describe_exit(rc):
    if rc is not None and rc < 0:
        import signal
        try:
            return "signal %s" % signal.Signals(-rc).name
        except ValueError:
            return "signal %d" % -rc
    return "exit %s" % rc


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


def image_errors(img, ref):
    """RMSE, PSNR (peak 1), largest per-pixel error (max over channels), share of pixels off by > 4/255."""
    from projectedtetra.compare import Difference
    d = Difference(img, ref)
    # 99 dB stands for identical pixels (the CSV and the charts need a finite number).
    return d.rmse, min(99.0, d.psnr), d.max, d.fraction_over(4.0 / 255.0)


def summarize_view(scene, view, method, cfg, info, status, load, refs):
    import numpy as np
    m = METHODS[method]
    row = dict(series=scene.get("series") or (
        "scaling" if scene["name"].startswith("star-") else "scenes"),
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
        r2 = image_errors(np.load(info["image_vtk_model"]),
                          refs[row["model"].replace("linear-tau", "vtk")])
        row["rmse_vtk_model"], row["psnr_vtk_model_db"], row["max_err_vtk_model"] = r2[:3]
    for k in ("first_ordering_used", "mesh_is_convex", "cells_in_cycles"):
        if k in info:
            row[k] = info[k]
    row["notes"] = "; ".join(info.get("notes", []))
    return row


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


def scene_references(s, size, cache, models=("linear-tau", "vtk")):
    """{view: {model: uint8 reference image}} for the opacity models (both by default; cached;
    logs the time of those rendered now)."""
    refs = {}
    for v in s["views"]:
        refs[v] = {}
        for model in models:
            refs[v][model], dt = reference_image(s, v, model, size, cache)
            if dt:
                log("  reference %s/%s %s: %.2f s" % (s["name"], v, model, dt))
    return refs


def measure_view(s, v, methods, cfg, mode, refs, run):
    """Every method on one scene and view: the skipped ones' rows, then one shared worker (a
    new one after a crash or a timeout, for the methods left), then the memory workers;
    -> ({method: row}, OpenGL description or None)."""
    separate = run["separate"]
    by_method, pending, timeouts = {}, [], {}
    for m in methods:
        why = skip_reason(cfg, mode, s, m, v)
        if why:
            row = summarize_view(s, v, m, cfg, None, "skipped", os.getloadavg()[0], refs)
            row["notes"] = why
            by_method[m] = row
            log("  %-17s %-10s skipped: %s" % (m, v, row["notes"]))
            continue
        pending.append(m)
        timeouts[m] = cfg.get("view_timeout", {}).get((m, v), cfg["timeout"])

    def on_result(m, outcome):
        info = outcome["info"]
        load = outcome["load1"] if outcome["load1"] is not None else os.getloadavg()[0]
        row = summarize_view(s, v, m, cfg, info, outcome["status"], load, refs)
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
        by_method[m] = row
        log_row(row)

    # Shared: one worker for the view, every method in turn on its window; a crash or a
    # timeout costs only that method (the rest go on in a new worker).
    _, gl = run_workers(s, v, pending, cfg, run["cache"], run["env"], run["image_dir"], timeouts,
                        separate=separate, report_gl=run["gl"] is None, on_result=on_result)
    if cfg["memory_processes"] and not separate:
        measure_memory(s, v, pending, by_method, cfg, run, timeouts)
    return by_method, gl


def measure_memory(s, v, ran, by_method, cfg, run, timeouts, include_first=False):
    """A memory worker of its own for every method that ran but the first of a shared worker
    (nothing ran before it there; include_first: that one too); its peak replaces the shared
    worker's in the row."""
    ok = [m for m in ran if by_method[m].get("median_s") is not None
          and (include_first or by_method[m].get("position") != 1)]
    mem, _ = run_workers(s, v, ok, cfg, run["cache"], run["env"], run["image_dir"], timeouts,
                         separate=True, memory_only=True) if ok else ({}, None)
    parts = []
    for m in ok:
        o = mem.get(m)
        row = by_method[m]
        if o and o["info"] and o["info"].get("mem_peak_mib") is not None:
            row["mem_peak_mib"] = o["info"]["mem_peak_mib"]
            row["mem_delta_mib"] = o["info"]["mem_delta_mib"]
            row["mem_from"] = "own process"
            parts.append("%s %+.0f (shared %+.0f)" % (m, row["mem_delta_mib"],
                                                      row["mem_shared_delta_mib"])
                         if row.get("mem_shared_delta_mib") is not None
                         else "%s %+.0f" % (m, row["mem_delta_mib"]))
        else:
            row["notes"] = "; ".join(x for x in (row.get("notes"), (
                "memory from the shared process: its own process %s"
                % (o["status"] if o else "gave no result"))) if x)
            parts.append("%s %s" % (m, o["status"] if o else "no result"))
    if parts:
        log("  memory, own processes, %s, MiB over the loaded mesh: %s" % (v, ", ".join(parts)))


def target_pairs(s, methods, tiny):
    """The targets' pairs of methods to interleave on this scene (see run_paired)."""
    pairs = []
    if "vtk-pt" in methods and "exact-centroid" in methods \
            and not s["name"].startswith("star-") or tiny:
        pairs.append(("exact-centroid", "vtk-pt"))
    if "vtk-pt" in methods and "classic-centroid" in methods and s["name"].startswith("star-") \
            and 2.5e5 <= s["tets"] <= 1e6 and not tiny:
        pairs.append(("classic-centroid", "vtk-pt"))
    return pairs


def measure_pair(s, v, a, b, cfg, run):
    """One interleaved pair on one scene and view; -> its row of targets.paired, or None."""
    result, status, load = run_pair(s, v, a, b, cfg, run["cache"], run["env"], run["image_dir"],
                                    one_window=not run["separate"])
    if not result:
        log("  paired %s / %s %s: %s" % (a, b, v, status))
        return None
    ta, tb = (sorted(result["paired"][x]) for x in (a, b))
    p = dict(scene=s["name"], view=v, tetrahedra=s["tets"], a=a, b=b, frames=len(ta),
             a_median_s=ta[len(ta) // 2], b_median_s=tb[len(tb) // 2], load1=load,
             one_window=result["one_window"],
             hidden_mapper_idle=result.get("hidden_mapper_idle"),
             toggle_ratio=result.get("toggle_ratio"),
             toggle_hidden_s=result.get("toggle_hidden_s"),
             toggle_removed_s=result.get("toggle_removed_s"))
    p["ratio_a_over_b"] = p["a_median_s"] / p["b_median_s"]
    toggle = ""
    if p["toggle_ratio"] is not None:
        toggle = "; %s hidden / removed %.2fx, hidden mapper %s" % (
            b, p["toggle_ratio"], "idle" if p["hidden_mapper_idle"] else "RAN")
    log("  paired %s / %s %-10s %d frames each, ABBA on %s: %.1f / %.1f ms = %.2fx, "
        "load %.1f%s" % (a, b, v, len(ta), "one window" if p["one_window"] else
                         "two windows", 1e3 * p["a_median_s"], 1e3 * p["b_median_s"],
                         p["ratio_a_over_b"], load, toggle))
    return p


def run_group(scene, view, methods, cfg, cache, env, image_dir, report_gl=False):
    """The interleaved group (ptbench_workers.run_group) in its own worker; -> (result or None,
    status, load, OpenGL description or None, {method: first_frame_s} of those set up)."""
    spec = worker_spec(scene, view, cfg, image_dir, group=list(methods), report_gl=report_gl)
    log_path = os.path.join(image_dir, "%s-%s-group.log" % (scene["name"], view))
    load = os.getloadavg()[0]
    proc, logf, spec_path = start_worker(spec, cache, env, log_path)
    reader = RecordReader(spec["result_path"])
    result, gl, status = None, None, "ok"
    started = time.monotonic()
    while True:
        try:
            rc = proc.wait(timeout=0.5)
        except subprocess.TimeoutExpired:
            rc = None
        for rec in reader.new():
            if rec.get("event") == "gl":
                gl = rec["gl"]
            elif rec.get("event") == "setup":
                log("  %-17s %-10s set up, first frame %.2f s" % (rec["method"], view,
                                                                 rec["first_frame_s"]))
            elif rec.get("event") == "group":
                result = rec
        if rc is not None:
            if rc != 0:
                status = "crashed (%s, see %s)" % (describe_exit(rc), log_path)
            break
        if time.monotonic() - started > cfg["group_timeout"]:
            proc.kill()
            proc.wait()
            status = "timeout (%d s)" % cfg["group_timeout"]
            break
    logf.close()
    for p in (spec_path, spec["result_path"]):
        if os.path.exists(p):
            os.remove(p)
    if result is None and status == "ok":
        status = "no result (see %s)" % log_path
    return result, status, load, gl


def measure_group(s, v, methods, cfg, run, refs):
    """A non-convex scene: every method in one window, frames interleaved (run_group), rows as
    the shared worker's; each of ours against VTK PT's frames at the same cameras; memory from
    the short workers. -> (rows by method, the group's summary for results.json or None)."""
    gcfg = dict(cfg, size=s["size"], frames=cfg["group_frames"],
                max_orbit_s=cfg["group_max_s"])
    result, status, load, gl = run_group(s, v, methods, gcfg, run["cache"], run["env"],
                                         run["image_dir"], report_gl=run["gl"] is None)
    run["gl"] = run["gl"] or gl
    by_method = {}
    for m in methods:
        info = result["infos"].get(m) if result else None
        row = summarize_view(s, v, m, gcfg, info, status, load, refs)
        row["worker"] = "group" if info else None
        if info:
            row["mem_from"] = "not measured"
        by_method[m] = row
        log_row(row)
    if result is None:
        log("  group %s: %s" % (v, status))
        return by_method, None
    if cfg["memory_processes"]:
        # Every method's memory from its own process (in the group they are all loaded).
        measure_memory(s, v, methods, by_method, gcfg, run, {}, include_first=True)
    times = {m: sorted(t) for m, t in result["paired"].items()}
    med = {m: t[len(t) // 2] for m, t in times.items() if t}
    g = dict(scene=s["name"], view=v, tetrahedra=s["tets"], size=s["size"],
             convexity=s.get("convexity"), frames=min(len(t) for t in times.values()),
             load1=load, hidden_mapper_idle=result.get("hidden_mapper_idle"),
             toggle_method=result.get("toggle_method"), toggle_ratio=result.get("toggle_ratio"),
             order=list(methods), medians_s=med, methods={})
    base = med.get("vtk-pt")
    for m in methods:
        r = by_method[m]
        e = dict(median_s=med.get(m), ordering_used=r.get("ordering_used"),
                 stages_s=[r.get("sort_s"), r.get("decompose_s"), r.get("draw_s")],
                 mapper_s=r.get("mapper_s"), psnr_db=r.get("psnr_db"), max_err=r.get("max_err"),
                 mem_delta_mib=r.get("mem_delta_mib"), first_frame_s=r.get("first_frame_s"))
        if base and med.get(m):
            e["vtk_pt_over_this"] = base / med[m]
            r["vtk_pt_ratio"] = e["vtk_pt_over_this"]
        g["methods"][m] = e
    log("  group %s: %d frames each, interleaved on one window; hidden mappers %s; %s hidden / "
        "removed %.2fx; VTK PT %.0f ms; VTK PT / ours: %s" % (
            v, g["frames"], "idle" if g["hidden_mapper_idle"] else "RAN", g["toggle_method"],
            g["toggle_ratio"] or 0, 1e3 * (base or 0), ", ".join(
                "%s %.2fx" % (m, e["vtk_pt_over_this"]) for m, e in g["methods"].items()
                if "vtk_pt_over_this" in e and m != "vtk-pt")))
    return by_method, g


def measure_scenes(scenes, cfg, mode, tiny, run):
    """Every scene: its references, every view's methods, the targets' interleaved pairs.
    run: dict(cache, env, image_dir, separate, gl=None); run["gl"] is set to the OpenGL
    description of the first worker. -> (rows, paired rows); each scene keeps its
    references in s["refs"] for the contact sheets."""
    rows, paired_rows = [], []
    run.setdefault("groups", [])
    for s in scenes:
        views = list(s["views"])
        if s.get("group"):
            methods = cfg["nonconvex_methods"]
            refs = scene_references(s, s["size"], run["cache"], models=cfg["nonconvex_models"])
            log("%s: %d tetrahedra, views %s, %dx%d, interleaved" % (
                s["name"], s["tets"], ", ".join(views), s["size"], s["size"]))
            for v in views:
                by_method, g = measure_group(s, v, methods, cfg, run, refs[v])
                rows.extend(by_method[m] for m in methods)
                if g:
                    run["groups"].append(g)
            s["refs"] = refs
            continue
        if s.get("series") == "scaling-nc":
            methods = cfg["scaling_nc_methods"]
            refs = scene_references(s, cfg["size"], run["cache"])
            log("%s: %d tetrahedra, view %s (non-convex scaling series)" % (
                s["name"], s["tets"], ", ".join(views)))
            for v in views:
                by_method, gl = measure_view(s, v, methods, cfg, mode, refs[v], run)
                run["gl"] = run["gl"] or gl
                rows.extend(by_method[m] for m in methods)
            s["refs"] = refs
            continue
        methods = cfg["scaling_methods"] if s["name"].startswith("star-") and not tiny \
            else cfg["methods"]
        methods = [m for m in methods if runs_on(m, s["name"])]
        shaded = any(METHODS[m].get("shade") for m in methods)
        refs = scene_references(s, cfg["size"], run["cache"],
                                models=("linear-tau", "vtk")
                                + (("linear-tau+shade", "vtk+shade") if shaded else ()))
        log("%s: %d tetrahedra, views %s" % (s["name"], s["tets"], ", ".join(views)))
        by_key = {}
        for v in views:
            by_method, gl = measure_view(s, v, methods, cfg, mode, refs[v], run)
            run["gl"] = run["gl"] or gl
            by_key.update({(m, v): row for m, row in by_method.items()})
        for m in methods:
            for v in views:
                rows.append(by_key[(m, v)])
        s["refs"] = refs
        for a, b in target_pairs(s, methods, tiny):
            if tiny:
                a = "classic-centroid"
            for v in views:
                p = measure_pair(s, v, a, b, cfg, run)
                if p:
                    paired_rows.append(p)
    return rows, paired_rows
