"""Scene files to VTK objects and back, and meshes to render.

The scene files are those every tool of the project reads (README.md,
"Scene files and the exact image"): tf.json, a transfer function as
{"color": [[s, r, g, b], ...], "opacity": [[s, a], ...], "unit_distance": d,
"background": [r, g, b], optional "opacity_model" and "isosurfaces": [[v, a] or
[v, a, r, g, b], ...], embedded isosurfaces: apply_isosurfaces}, and camera.json, a
vtkCamera as {"position", "focal_point", "view_up", "view_angle",
"parallel_projection", "parallel_scale", optional "clipping_range"}.

    from projectedtetra import scene
    prop = scene.property_from_tf(scene.read_json("tf.json"))
    camera = scene.camera_from_dict(scene.read_json("camera.json"))
    mesh = scene.tetrahedra(scene.read_dataset("mesh.vtu"))
"""
import json
import os


def property_from_tf(tf):
    """A vtkVolumeProperty for a tf.json document: RGB colour and scalar opacity, piecewise
    linear and clamped, the unit distance, linear interpolation, no shading. (The background
    and the opacity model are not the property's: the renderer and the mapper take them.)"""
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


def apply_isosurfaces(tf, prop, target):
    """tf.json's optional "isosurfaces" ([[v, a] or [v, a, r, g, b], ...]: value, opacity in
    [0, 1], optional colour; README "Isosurfaces") onto the property's isovalues and a
    vtkPTVolumeMapper's or vtkPTReferenceRenderer's (`target`) opacities and colours, with
    EmbeddedIsosurfaces on; without the key, EmbeddedIsosurfaces off. Returns the count."""
    entries = tf.get("isosurfaces") or []
    values = prop.GetIsoSurfaceValues()
    values.SetNumberOfContours(len(entries))
    target.RemoveAllIsosurfaceStyles()
    for i, entry in enumerate(entries):
        if len(entry) not in (2, 5):
            raise ValueError("isosurfaces: each must be [v, a] or [v, a, r, g, b]")
        values.SetValue(i, float(entry[0]))
        target.SetIsosurfaceOpacity(i, float(entry[1]))
        if len(entry) == 5:
            target.SetIsosurfaceColor(i, *[float(c) for c in entry[2:]])
    target.SetEmbeddedIsosurfaces(1 if entries else 0)
    return len(entries)


def tf_from_property(prop, background, opacity_model=None):
    """The tf.json document of a vtkVolumeProperty's first component (its colour and opacity
    nodes; midpoints and sharpness, which tf.json cannot say, are dropped), with `background`
    and, when given, `opacity_model` ("vtk" or "linear-tau")."""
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
    if opacity_model:
        tf["opacity_model"] = opacity_model
    return tf


def camera_from_dict(doc, camera=None):
    """Sets `camera` (a new vtkCamera if None) from a camera.json document and returns it.
    view_angle defaults to 30, parallel_scale to 1; without clipping_range the camera's own
    is left (reset it to the data with a renderer, as VTK does)."""
    if camera is None:
        from vtkmodules.vtkRenderingCore import vtkCamera

        camera = vtkCamera()
    camera.SetPosition(doc["position"])
    camera.SetFocalPoint(doc["focal_point"])
    camera.SetViewUp(doc["view_up"])
    camera.SetViewAngle(doc.get("view_angle", 30.0))
    camera.SetParallelProjection(1 if doc.get("parallel_projection") else 0)
    camera.SetParallelScale(doc.get("parallel_scale", 1.0))
    if "clipping_range" in doc:
        camera.SetClippingRange(doc["clipping_range"])
    return camera


def camera_to_dict(camera):
    """The camera.json document of a vtkCamera, clipping range included."""
    return {"position": list(camera.GetPosition()), "focal_point": list(camera.GetFocalPoint()),
            "view_up": list(camera.GetViewUp()), "view_angle": camera.GetViewAngle(),
            "parallel_projection": bool(camera.GetParallelProjection()),
            "parallel_scale": camera.GetParallelScale(),
            "clipping_range": list(camera.GetClippingRange())}


def read_json(path):
    """A scene file (tf.json, camera.json) as a dict."""
    with open(path) as f:
        return json.load(f)


def dumps(doc):
    """JSON text with one top-level key a line: scene files that read well and diff by key."""
    lines = ["  %s: %s" % (json.dumps(k), json.dumps(v)) for k, v in doc.items()]
    return "{\n" + ",\n".join(lines) + "\n}\n"


def write_json(path, doc):
    """Writes a scene file as dumps() lays it out."""
    with open(path, "w") as f:
        f.write(dumps(doc))


def read_dataset(path):
    """The data set in a VTK file: legacy (.vtk) or any XML format (.vtu, .vti, ...)."""
    if os.path.splitext(path)[1].lower() == ".vtk":
        from vtkmodules.vtkIOLegacy import vtkGenericDataObjectReader

        reader = vtkGenericDataObjectReader()
    else:
        from vtkmodules.vtkIOXML import vtkXMLGenericDataObjectReader

        reader = vtkXMLGenericDataObjectReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def tetrahedra(data):
    """`data` (any vtkDataSet) as a vtkUnstructuredGrid of tetrahedra, by vtkPTTetrahedralize
    (tetrahedra pass through; hexahedra in the paper's 5-tetrahedra checkerboard), detached
    from the filter."""
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid

    from .vtkPTFilters import vtkPTTetrahedralize

    tetrahedralize = vtkPTTetrahedralize()
    tetrahedralize.SetInputData(data)
    tetrahedralize.Update()
    mesh = vtkUnstructuredGrid()
    mesh.ShallowCopy(tetrahedralize.GetOutput())
    return mesh
