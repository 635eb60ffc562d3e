"""ptbench: what a run writes: results.csv, the targets (ratios measured, not asserted),
summary.md's tables and text, results.json, the machine it ran on; and --verify's check that
those outputs are there and well formed.
"""
import csv
import json
import math
import os
import platform
import subprocess
import sys
import time

from ptbench_common import REPO, clean, human
from ptbench_methods import METHODS


CSV_FIELDS = ["series", "scene", "view", "tetrahedra", "method", "family", "model", "width",
              "height", "status", "first_frame_s", "setup_s", "frames", "median_s", "min_s",
              "q1_s", "q3_s", "max_s", "fps", "sort_s", "decompose_s", "draw_s", "mapper_s",
              "first_sort_s", "first_decompose_s", "first_draw_s", "first_mapper_s",
              "mem_peak_mib", "mem_delta_mib", "mem_from", "mem_shared_peak_mib",
              "mem_shared_delta_mib", "mem_shared_rss_before_mib", "rmse", "psnr_db", "max_err",
              "bad_px",
              "rmse_vtk_model", "psnr_vtk_model_db", "max_err_vtk_model", "triangles",
              "cells_behind_eye", "ordering_used", "first_ordering_used", "mesh_is_convex",
              "cells_in_cycles", "vtk_pt_ratio", "abuffer_fragments", "abuffer_fallback_frames",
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


def scaling_nc_table(rows, methods):
    """The non-convex scaling series: one column per mesh (its name and size)."""
    cols = sorted({(r["tetrahedra"], r["scene"]) for r in rows if r["series"] == "scaling-nc"})
    if not cols:
        return ""
    lines = ["| method | " + " | ".join("%s %s" % (n, human(t)) for t, n in cols) + " |",
             "|---|" + "---:|" * len(cols)]
    for m in methods:
        cells = []
        for t, n in cols:
            r = get(rows, n, "scaling", m)
            cells.append("%.0f ms" % (1e3 * r["median_s"]) if r else "-")
        if any(c != "-" for c in cells):
            lines.append("| %s | %s |" % (m, " | ".join(cells)))
    return "\n".join(lines)


def ms(x):
    return "-" if x is None else "%.0f" % (1e3 * x)


def nonconvex_text(groups, rows):
    """summary.md's section on the non-convex meshes: per mesh, every method's interleaved
    median, the ratio VTK PT / it from the same orbit steps, the ordering that drew, the stage
    timers, the error against the exact image and the peak memory."""
    if not groups:
        return ""
    out = ["Non-convex meshes made from ../shared/data (README.md next to ptbench.py, "
           "\"Non-convex meshes\"): every method on one window, frames interleaved on one "
           "orbit (setup order, then reversed, every step: A B .. B A), the others hidden. "
           "Ratio = VTK PT's median / the method's median over the same steps (higher is "
           "better). Stages: our mapper's timers (SynchronizeTiming on), medians of the "
           "interleaved frames. Error: the first frame against vtkPTReferenceRenderer's exact "
           "image (linear-tau) at the same size and camera."]
    for g in groups:
        c = g.get("convexity") or {}
        out.append("")
        out.append("**%s/%s**, %d tetrahedra, %dx%d, %d steps%s; vtkPTMPVOSort: %s, %s "
                   "component(s), %s reflex boundary edges; hidden mappers %s, %s hidden / "
                   "removed %.2fx." % (
                       g["scene"], g["view"], g["tetrahedra"], g["size"], g["size"], g["frames"],
                       ", load %.1f" % g["load1"] if g.get("load1") is not None else "",
                       "convex" if c.get("convex") else "not convex", c.get("components", "?"),
                       c.get("reflex_edges", "?"), "idle" if g["hidden_mapper_idle"] else "RAN",
                       g.get("toggle_method"), g.get("toggle_ratio") or 0))
        out.append("")
        out.append("| method | ordering used | ms / frame | VTK PT / it | sort ms | classify+"
                   "decompose ms | draw ms | max err | PSNR dB | peak MiB over mesh |")
        out.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
        for m in g["order"]:
            e = g["methods"][m]
            r = get(rows, g["scene"], g["view"], m) or {}
            label = m + (" (default)" if m.endswith("-auto") else "")
            st = e["stages_s"]
            out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                label, e.get("ordering_used") or ("-" if m.startswith("vtk") else "?"),
                ms(e["median_s"]),
                "%.2fx" % e["vtk_pt_over_this"] if "vtk_pt_over_this" in e and m != "vtk-pt"
                else "1" if m == "vtk-pt" else "-",
                ms(st[0]), ms(st[1]), ms(st[2]),
                "%d/255" % round(255 * e["max_err"]) if e.get("max_err") is not None else "-",
                "%.1f" % e["psnr_db"] if e.get("psnr_db") is not None else "-",
                "%+.0f" % r["mem_delta_mib"] if r.get("mem_delta_mib") is not None else "-"))
    return "\n".join(out)


def in_scaling(r):
    """The binary stars, the built-in scene's own view among them (same transfer function, camera)."""
    return r["series"] == "scaling" or (r["scene"] == "builtin" and r["view"] == "paper")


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


def run_command(args):
    """The command that regenerates this run's kind of results (summary.md, results.json)."""
    import shlex
    extra = [a for a in sys.argv[1:] if a not in ("--full", "--tiny")]
    return "xvfb-run -a -s \"-screen 0 1280x1024x24 -noreset\" /usr/bin/python3 " \
           "Testing/Benchmark/ptbench.py" + (" --full" if args.full else " --tiny" if args.tiny
                                             else "") + \
           ("" if not extra else " " + shlex.join(extra))


def ours_under_both_models(rows, methods):
    """summary.md's table of our methods' PSNR under both opacity models; [] if none."""
    ours = [r for r in rows if r.get("psnr_vtk_model_db") is not None and r["series"] == "scenes"]
    if not ours:
        return []
    lines = ["| scene/view | " + " | ".join(m for m in methods
                                          if METHODS[m]["family"] == "ours") + " |",
             "|---|" + "---:|" * sum(METHODS[m]["family"] == "ours" for m in methods)]
    order = []
    for r in ours:
        if (r["scene"], r["view"]) not in order:
            order.append((r["scene"], r["view"]))
    for s, v in order:
        cells = []
        for m in methods:
            if METHODS[m]["family"] != "ours":
                continue
            r = get(rows, s, v, m)
            cells.append("%.1f / %.1f" % (r["psnr_db"], r["psnr_vtk_model_db"])
                         if r and r.get("psnr_vtk_model_db") is not None else "-")
        lines.append("| %s/%s | %s |" % (s, v, " | ".join(cells)))
    return lines


def summary_text(run, cfg, rows, targets, charts):
    """summary.md. run: dict(mode, machine, gl, backend, threads, load_start, load_end,
    elapsed, separate, skipped, rebuilt, command)."""
    machine, gl = run["machine"], run["gl"]
    summary = []
    summary.append("ptbench %s mode, %dx%d, %d orbit frames; %s" % (
        run["mode"], cfg["size"], cfg["size"], cfg["frames"], time.strftime("%Y-%m-%d %H:%M")))
    summary.append("")
    summary.append("Machine: %s, %d cores, %s; %s; vtkSMPTools %s (%d threads). Load "
                   "average %.2f at start, %.2f at end (other jobs share the machine). Run took "
                   "%.0f s. Source: %s." % (
                       machine["cpu"], machine["cores"], machine["memory"],
                       "; ".join(" ".join(g.split()) for g in (gl or ["OpenGL ?"])),
                       run["backend"], run["threads"], run["load_start"][0], run["load_end"][0],
                       run["elapsed"], machine["source"] or "?"))
    summary.append("")
    summary.append(design_text(run["separate"], cfg["memory_processes"]))
    summary.append("")
    summary.append("Median time per orbit frame / PSNR of the first frame against the exact "
                   "image (linear-tau model; vtk-resample128 against VTK's model):")
    summary.append("")
    summary.append(headline_table(
        [r for r in rows if r["series"] not in ("nonconvex", "scaling-nc")], cfg["methods"]))
    st = scaling_table(rows, cfg["methods"])
    if st:
        summary.append("")
        summary.append("Scaling (binary star, built-in transfer function and camera), median time "
                       "per frame:")
        summary.append("")
        summary.append(st)
    nt = scaling_nc_table(rows, cfg.get("scaling_nc_methods", []))
    if nt:
        summary.append("")
        summary.append("Scaling, non-convex meshes (ptbench_scenes.MADE, their own transfer "
                       "function and camera, view `scaling`), median time per frame, %dx%d, "
                       "each method's own run (not interleaved):" % (cfg["size"], cfg["size"]))
        summary.append("")
        summary.append(nt)
    nc = nonconvex_text(run.get("groups"), rows)
    if nc:
        summary.append("")
        summary.append(nc)
    both = ours_under_both_models(rows, cfg["methods"])
    if both:
        summary.append("")
        summary.append("Our methods under both opacity models (PSNR dB, linear-tau / vtk):")
        summary.append("")
        summary.extend(both)
    tt = targets_text(targets)
    if tt:
        summary.append("")
        summary.append(tt)
    if run["skipped"]:
        summary.append("")
        summary.append("Skipped (data absent): " + ", ".join(run["skipped"]))
    if run["rebuilt"]:
        summary.append("")
        summary.append("WARNING: the build changed during the run (%s): rows mix two builds."
                       % ", ".join(os.path.basename(p) for p in run["rebuilt"]))
    summary.append("")
    summary.append("Charts: " + ", ".join(charts))
    summary.append("")
    summary.append("Regenerate: " + run["command"])
    return "\n".join(summary) + "\n"


def write_results_json(path, run, cfg, scenes, rows, targets, charts):
    """results.json: the machine, the configuration, every row (without its image path), the
    targets and the charts' names."""
    doc = dict(machine=run["machine"], mode=run["mode"], command=run["command"],
               elapsed_s=run["elapsed"],
               config=dict(size=cfg["size"], frames=cfg["frames"], max_orbit_s=cfg["max_orbit_s"],
                           methods={m: METHODS[m] for m in cfg["methods"]},
                           scenes=[dict(name=s["name"], tetrahedra=s["tets"], points=s["points"],
                                        source=s["source"], views=list(s["views"]))
                                   for s in scenes], skipped=run["skipped"],
                           opacity_models="VTK's unstructured mappers and ours: linear-tau; "
                                          "vtk-resample128: vtk",
                           processes=design_text(run["separate"], cfg["memory_processes"])),
               rows=[{k: v for k, v in r.items() if k != "image"} for r in rows],
               targets=targets, nonconvex=run.get("groups", []), charts=charts)
    with open(path, "w") as f:
        json.dump(clean(doc), f, indent=1)
