"""ptbench: the worker process (ptbench.py --worker SPEC). It renders one scene and view with
every method in turn on one window (or one method: --separate-processes; or an interleaved
pair: run_paired), and writes each method's measurements to its result file as one JSON
line as soon as they are taken, so that a crash costs only the method it happened in.
"""
import json
import os
import time

from ptbench_common import clean
from ptbench_methods import METHODS, make_mapper
from ptbench_scenes import read_vtu


def setup_vtk():
    """STDThread SMP backend (Debian's VTK defaults to Sequential); returns (backend, threads)."""
    from vtkmodules.vtkCommonCore import vtkSMPTools, vtkStringOutputWindow, vtkOutputWindow
    vtkSMPTools.SetBackend("STDThread")
    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    return vtkSMPTools.GetBackend(), vtkSMPTools.GetEstimatedNumberOfThreads(), window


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
    import projectedtetra.images  # noqa: F401
    import projectedtetra.scene  # noqa: F401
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
    if spec.get("group"):
        return run_group(spec, emit, messages)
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
    from projectedtetra.images import grab_rgb
    from projectedtetra.scene import camera_from_dict, property_from_tf
    from vtkmodules.vtkRenderingCore import vtkVolume
    frames = spec["frames"]
    ours = METHODS[method]["family"] == "ours"
    memory_only = spec.get("memory_only", False)
    info = dict(view=view, notes=[])
    camera = renderer.GetActiveCamera()
    camera_from_dict(v["camera"], camera)
    prop = property_from_tf(v["tf"])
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
    image = grab_rgb(window)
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
        camera_from_dict(v["camera"], camera)
        window.Render()
        window.WaitForCompletion()
        if not mapper.GetLastFrameFellBack():
            image = grab_rgb(window)
            info["notes"].append("first frame drawn in cell order (A-buffer growing); image "
                                 "from a later frame at the same camera")
        else:
            info["notes"].append("A-buffer over budget at the scene camera: image in cell order")
    prefix = os.path.join(spec["image_dir"], "%s-%s-%s" % (spec["scene"], method, view))
    if ours and spec.get("vtk_model", True):
        # The same first view under VTK's opacity model: one more frame, untimed.
        camera_from_dict(v["camera"], camera)
        mapper.SetOpacityModel(0)
        window.Render()
        window.WaitForCompletion()
        if not memory_only:
            np.save(prefix + "-vtkmodel.npy", grab_rgb(window))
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
    from projectedtetra.scene import camera_from_dict, property_from_tf
    size, frames = spec["size"], spec["frames"]
    mesh = read_vtu(spec["mesh_path"])
    (view, v), = spec["views"].items()
    one_window = spec.get("one_window", True)
    shared = open_window(size, v["tf"]["background"]) if one_window else None
    if shared:
        camera_from_dict(v["camera"], shared[1].GetActiveCamera())
    sides = []
    from vtkmodules.vtkRenderingCore import vtkVolume
    for method in spec["paired"]:
        emit(event="start", method=method, view=view, load1=os.getloadavg()[0])
        window, renderer = shared or open_window(size, v["tf"]["background"])
        if not shared:
            camera_from_dict(v["camera"], renderer.GetActiveCamera())
        mapper = make_mapper(method, mesh, {})
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(property_from_tf(v["tf"]))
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
            camera_from_dict(v["camera"], side["camera"])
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


def mapper_state(method, mapper, info):
    """Our mapper's counters after a frame, into info (first frame)."""
    info["triangles"] = mapper.GetNumberOfTrianglesDrawn()
    info["cells_behind_eye"] = mapper.GetNumberOfCellsBehindEye()
    if METHODS[method]["order"] in ("abuffer", "auto"):
        info["abuffer_fragments"] = mapper.GetLastABufferFragments()
    if METHODS[method]["order"] in ("mpvo", "auto") and hasattr(mapper, "GetMPVOSort"):
        sort = mapper.GetMPVOSort()
        if sort is not None and sort.GetNumberOfAdjacencyBuilds() > 0:
            info["mesh_is_convex"] = bool(sort.GetMeshIsConvex())
            info["cells_in_cycles"] = int(mapper.GetLastNumberOfCellsInCycles())


def run_group(spec, emit, messages):
    """Several methods on one window, frames interleaved on one orbit (ABBA generalized).

    Every method is set up in turn (its volume added, the others hidden), its setup and first
    frame timed and its first image grabbed; then each method renders one uncounted frame
    at the scene camera (the A-buffer has grown, every shader is compiled). Each orbit step
    turns the camera by 1 degree and renders every method at that camera, in the setup order
    on even steps and in the reverse order on odd ones, so that every method sees the same
    drift of the machine's load; VTK PT's frames at the same cameras give each of ours its
    ratio. The hidden volumes' mappers must stay idle (vtkVolume visibility 0), checked on
    every frame, and the first method's frames with the others hidden are timed against its
    frames with them removed from the renderer (toggle_ratio, interleaved, 2 each).
    The result (one "group" record) has an info per method as measure_method gives it
    (first frame, frame times, stage timers, ordering used, image) and the frame times.
    """
    import numpy as np
    from projectedtetra.images import grab_rgb
    from projectedtetra.scene import camera_from_dict, property_from_tf
    from vtkmodules.vtkRenderingCore import vtkVolume
    mesh = read_vtu(spec["mesh_path"])
    (view, v), = spec["views"].items()
    window, renderer = open_window(spec["size"], v["tf"]["background"])
    if spec.get("report_gl"):
        caps = window.ReportCapabilities()
        emit(event="gl", gl=[l.strip() for l in caps.splitlines() if l.strip().startswith(
            ("OpenGL renderer string", "OpenGL version string"))])
    camera = renderer.GetActiveCamera()
    sides = []

    def show(side):
        for s in sides:
            s["volume"].SetVisibility(1 if s is side else 0)

    def frame(side):
        """Renders side alone: (seconds, every hidden mapper idle); VTK's messages kept."""
        show(side)
        hidden = [(s["mapper"], s["mapper"].GetTimeToDraw()) for s in sides if s is not side]
        mark = len(messages.GetOutput() or "")
        t = time.perf_counter()
        window.Render()
        window.WaitForCompletion()
        dt = time.perf_counter() - t
        side["messages"] += (messages.GetOutput() or "")[mark:]
        return dt, all(m.GetTimeToDraw() == before for m, before in hidden)

    for position, method in enumerate(spec["group"], start=1):
        emit(event="start", method=method, view=view, load1=os.getloadavg()[0])
        ours = METHODS[method]["family"] == "ours"
        info = dict(view=view, notes=[], position=position)
        camera_from_dict(v["camera"], camera)
        for s in sides:
            s["volume"].SetVisibility(0)
        mark = len(messages.GetOutput() or "")
        t0 = time.perf_counter()
        mapper = make_mapper(method, mesh, info)
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(property_from_tf(v["tf"]))
        renderer.AddVolume(volume)
        window.Render()
        window.WaitForCompletion()
        info["first_frame_s"] = time.perf_counter() - t0
        image = grab_rgb(window)
        side = dict(method=method, mapper=mapper, volume=volume, info=info, times=[], stages=[],
                    used=set(), fallbacks=0, ours=ours,
                    messages=(messages.GetOutput() or "")[mark:])
        sides.append(side)
        if ours:
            info["first_stages"] = [mapper.GetLastSortTime(), mapper.GetLastDecomposeTime(),
                                    mapper.GetLastDrawTime(), mapper.GetLastRenderTime()]
            info["first_ordering_used"] = mapper.GetOrderingName(mapper.GetLastOrderingUsed())
            mapper_state(method, mapper, info)
            if METHODS[method]["order"] in ("abuffer", "auto") and mapper.GetLastFrameFellBack():
                # The first frame outgrew the A-buffer's first allocation: the image compared
                # is a frame at the same camera once it has grown.
                frame(side)
                if not mapper.GetLastFrameFellBack():
                    image = grab_rgb(window)
                    info["notes"].append("first frame drawn in cell order (A-buffer growing); "
                                         "image from a later frame at the same camera")
                else:
                    info["notes"].append("A-buffer over budget at the scene camera: image in "
                                         "cell order")
        path = os.path.join(spec["image_dir"], "%s-%s-%s.npy" % (spec["scene"], method, view))
        np.save(path, image)
        info["image"] = path
        emit(event="setup", method=method, view=view, first_frame_s=info["first_frame_s"])

    idle = True
    result = dict(view=view, one_window=True)
    camera_from_dict(v["camera"], camera)
    if len(sides) > 1:
        a, others = sides[0], sides[1:]
        frame(a)
        hidden_t, removed_t = [], []
        for k in range(spec.get("toggle_frames", 2)):
            for state in (("hidden", "removed") if k % 2 == 0 else ("removed", "hidden")):
                camera.Azimuth(1.0)
                if state == "removed":
                    for s in others:
                        renderer.RemoveVolume(s["volume"])
                dt, ok = frame(a)
                (removed_t if state == "removed" else hidden_t).append(dt)
                idle = idle and ok
                if state == "removed":
                    for s in others:
                        renderer.AddVolume(s["volume"])
        result["toggle_method"] = a["method"]
        result["toggle_hidden_s"] = float(np.median(hidden_t))
        result["toggle_removed_s"] = float(np.median(removed_t))
        result["toggle_ratio"] = result["toggle_hidden_s"] / result["toggle_removed_s"]
    camera_from_dict(v["camera"], camera)
    for s in sides:  # warm: A-buffers grown, shaders compiled, orders built; not counted
        _, ok = frame(s)
        idle = idle and ok

    def record(side):
        m = side["mapper"]
        if not side["ours"]:
            return
        side["stages"].append([m.GetLastSortTime(), m.GetLastDecomposeTime(), m.GetLastDrawTime(),
                               m.GetLastRenderTime()])
        side["used"].add(m.GetOrderingName(m.GetLastOrderingUsed()))
        if METHODS[side["method"]]["order"] in ("abuffer", "auto"):
            side["fallbacks"] += int(m.GetLastFrameFellBack())
            side["info"]["abuffer_fragments"] = max(side["info"].get("abuffer_fragments", 0),
                                                    m.GetLastABufferFragments())

    frames = spec["frames"]
    start = time.perf_counter()
    for f in range(frames):
        camera.Azimuth(1.0)
        for side in (sides if f % 2 == 0 else sides[::-1]):
            dt, ok = frame(side)
            side["times"].append(dt)
            record(side)
            idle = idle and ok
        if f + 1 >= spec["min_frames"] and time.perf_counter() - start > spec["max_orbit_s"] \
                and f + 1 < frames:
            for s in sides:
                s["info"]["notes"].append("orbit cut at %d of %d frames (over %.0f s)"
                                          % (f + 1, frames, spec["max_orbit_s"]))
            break
    infos = {}
    for s in sides:
        info = s["info"]
        info["frame_times"] = s["times"]
        if s["ours"]:
            info["stages"] = s["stages"]
            info["ordering_used"] = "+".join(sorted(s["used"]))
            if METHODS[s["method"]]["order"] == "auto":
                info["notes"].append("automatic ordering drew with " + info["ordering_used"])
            if METHODS[s["method"]]["order"] in ("abuffer", "auto"):
                info["abuffer_fallback_frames"] = s["fallbacks"]
                if s["fallbacks"]:
                    info["notes"].append("A-buffer over budget on %d of %d orbit frames (drawn "
                                         "again in cell order)" % (s["fallbacks"], len(s["times"])))
        text = s["messages"]
        if "ERROR" in text:
            info["status"] = "vtk-error"
            info["notes"].append(summarize_vtk_messages(text))
        else:
            info["status"] = "ok"
            if "Warning" in text:
                info["notes"].append(summarize_vtk_messages(text))
        info["worker"] = "group"
        infos[s["method"]] = info
    result["infos"] = infos
    result["paired"] = {s["method"]: s["times"] for s in sides}
    result["hidden_mapper_idle"] = idle
    emit(event="group", **result)
    return 0
