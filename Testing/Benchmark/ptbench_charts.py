"""ptbench: the charts (matplotlib, Agg): time against PSNR per scene-view (pareto.png), the
scaling series (scaling.png) and contact sheets of the hardest scene-views (images and their
errors against the reference)."""
import os

from ptbench_common import human
from ptbench_report import get, in_scaling


STYLE = {  # colour, marker
    "classic-centroid": ("#1f77b4", "o"), "classic-mpvo": ("#4fa3e0", "o"),
    "classic-abuffer": ("#0b3d6b", "o"), "classic-auto": ("#9ecae1", "h"),
    "exact-centroid": ("#2ca02c", "s"), "exact-mpvo": ("#7fd17f", "s"),
    "exact-abuffer": ("#145214", "s"), "exact-auto": ("#c7e9c0", "H"),
    "vtk-pt": ("#d62728", "^"), "vtk-zsweep": ("#ff7f0e", "v"),
    "vtk-bunyk": ("#9467bd", "D"), "vtk-bunyk-linear": ("#c5b0d5", "D"),
    "vtk-resample128": ("#7f7f7f", "P"),
    "classic-shaded": ("#1f77b4", "*"), "exact-shaded": ("#2ca02c", "*"),
}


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
        if r["series"] in ("scenes", "nonconvex") and r.get("median_s") is not None \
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
        first = next(r for r in rows if r["scene"] == s and r["view"] == v)
        size = "" if first["width"] == rows[0]["width"] else ", %dx%d" % (first["width"],
                                                                        first["height"])
        ax.set_title("%s / %s (%s tets%s)" % (s, v, human(first["tetrahedra"]), size),
                     fontsize=9)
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


def chart_scaling(rows, methods, path, nc_methods=()):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    scal = [r for r in rows if in_scaling(r) and r.get("median_s") is not None]
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for m in methods:
        pts = sorted((r["tetrahedra"], r["median_s"], r["min_s"], r["max_s"])
                     for r in scal if r["method"] == m)
        if len(pts) < 2:  # a method with the built-in scene's point only is no series
            continue
        n, t, lo, hi = map(np.array, zip(*pts))
        c, mk = STYLE[m]
        ax.errorbar(n, 1e3 * t, yerr=[1e3 * (t - lo), 1e3 * (hi - t)], color=c, marker=mk,
                    capsize=2, label=m, lw=1.2, ms=5, mec="k", mew=0.4)
    # The non-convex series (made meshes, their own view): dashed, open markers, each point
    # named by its mesh.
    nc = [r for r in rows if r["series"] == "scaling-nc" and r.get("median_s") is not None]
    for m in nc_methods:
        pts = sorted((r["tetrahedra"], r["median_s"], r["min_s"], r["max_s"], r["scene"])
                     for r in nc if r["method"] == m)
        if not pts:
            continue
        n, t, lo, hi = (np.array([p[k] for p in pts]) for k in range(4))
        # The method's family colour (the -auto ones are pale in STYLE), open markers.
        c, mk = STYLE[{"classic-auto": "classic-centroid",
                       "exact-auto": "exact-centroid"}.get(m, m)][0], STYLE[m][1]
        ax.errorbar(n, 1e3 * t, yerr=[1e3 * (t - lo), 1e3 * (hi - t)], color=c, marker=mk,
                    capsize=2, label="%s, non-convex" % m, lw=1.0, ls="--", ms=6, mfc="none",
                    mec=c, mew=1.0)
        if m == "vtk-pt":
            for p in pts:
                ax.annotate(p[4], (p[0], 1e3 * p[1]), fontsize=6, xytext=(3, 4),
                            textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("tetrahedra")
    ax.set_ylabel("median ms / frame (bars: min-max)")
    ax.set_title("Scaling: binary star (solid)%s, %dx%d" % (
        ", non-convex meshes (dashed)" if nc else "", rows[0]["width"], rows[0]["height"]),
        fontsize=10)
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
    for m, ls in (("classic-auto", ":"), ("exact-auto", "-.")):
        pts = sorted((r["tetrahedra"], r.get("sort_s"), r.get("decompose_s"), r.get("draw_s"))
                     for r in nc if r["method"] == m and r.get("sort_s") is not None)
        if not pts or m not in nc_methods:
            continue
        n, so, de, dr = map(np.array, zip(*pts))
        for val, name, col in ((so, "sort", "#8c564b"), (de, "classify+decompose", "#e377c2"),
                               (dr, "draw", "#17becf")):
            ax2.plot(n, 1e3 * val, ls=ls, color=col, marker="x", ms=4,
                     label="%s, non-convex: %s" % (m, name))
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
    if "vtk" in refs_by_view:
        ax.imshow(refs_by_view["vtk"])
        ax.set_title("reference, vtk model", fontsize=6)
    else:
        ax.axis("off")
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


def hardest_views(rows, count, tiny):
    """The `count` scene-views with the lowest median PSNR over the methods."""
    cand = {}
    for r in rows:
        if r.get("psnr_db") is not None and (r["series"] == "scenes" or tiny):
            cand.setdefault((r["scene"], r["view"]), []).append(r["psnr_db"])
    return sorted(cand, key=lambda k: sorted(cand[k])[len(cand[k]) // 2])[:count]


def write_charts(rows, scenes, cfg, out_dir, tiny):
    """pareto.png, scaling.png (when there is a scaling series, not in --tiny) and a contact
    sheet for each of the hardest scene-views (old sheets removed); -> the files' names."""
    charts = []
    methods = list(cfg["methods"]) + [m for m in cfg.get("nonconvex_methods", [])
                                      if m not in cfg["methods"]]
    chart_pareto(rows, methods, os.path.join(out_dir, "pareto.png"))
    charts.append("pareto.png")
    if any(r["series"] in ("scaling", "scaling-nc") for r in rows) and not tiny:
        chart_scaling(rows, cfg["methods"], os.path.join(out_dir, "scaling.png"),
                      cfg.get("scaling_nc_methods", ()))
        charts.append("scaling.png")
    for p in os.listdir(out_dir):
        if p.startswith("contact-") and p.endswith(".png"):
            os.remove(os.path.join(out_dir, p))
    for s in scenes:  # the non-convex scenes, each method's image beside the reference
        if s.get("group") and s.get("refs"):
            for v in s["views"]:
                if any(get(rows, s["name"], v, m) for m in cfg["nonconvex_methods"]):
                    name = "contact-%s-%s.png" % (s["name"], v)
                    chart_contact(rows, s["refs"][v], s["name"], v, cfg["nonconvex_methods"],
                                  os.path.join(out_dir, name))
                    charts.append(name)
    for sname, v in hardest_views(rows, cfg["hardest"], tiny):
        s = next(x for x in scenes if x["name"] == sname)
        name = "contact-%s-%s.png" % (sname, v)
        chart_contact(rows, s["refs"][v], sname, v, cfg["methods"], os.path.join(out_dir, name))
        charts.append(name)
    return charts
