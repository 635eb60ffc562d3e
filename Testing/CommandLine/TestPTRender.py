#!/usr/bin/env python3
"""Command-line tests of ptrender, one case per ctest test.

usage: TestPTRender.py --ptrender EXE --output-dir DIR [--data-dir DIR] CASE

Every case runs ptrender in its own folder DIR/CASE (created afresh), where
it also writes the bad input files it needs. Exit status: 0 pass, 1 fail,
125 skip (data file absent). Run with the system Python (/usr/bin/python3):
it needs numpy, and vtkmodules with the build's projectedtetra package
(PYTHONPATH = the build's lib/python3/site-packages) to read PNGs.
"""
import argparse
import json
import os
import struct
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from ptrendertest import (CUBE_CELL_SCALARS, CUBE_POINTS, TRANSPARENT_TF,  # noqa: E402
                          Context as RunContext, check, load_npy, load_png, run_case)

SKIP = 125

# A unit cube in the five tetrahedra of the paper's Figure 1.
TINY_MESH = """# vtk DataFile Version 3.0
ptrender test: a cube in five tetrahedra
ASCII
DATASET UNSTRUCTURED_GRID
""" + CUBE_POINTS + """POINT_DATA 8
SCALARS temperature float 1
LOOKUP_TABLE default
0 0.2 0.2 0.5 0.2 0.5 0.5 1
"""

# The same cube as VTK XML, every array inline in ASCII.
TINY_VTU = """<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <UnstructuredGrid>
    <Piece NumberOfPoints="8" NumberOfCells="5">
      <PointData Scalars="temperature">
        <DataArray type="Float32" Name="temperature" format="ascii">0 0.2 0.2 0.5 0.2 0.5 0.5 1</DataArray>
      </PointData>
      <Points>
        <DataArray type="Float32" NumberOfComponents="3" format="ascii">
          0 0 0  1 0 0  0 1 0  1 1 0  0 0 1  1 0 1  0 1 1  1 1 1</DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">
          0 1 2 4  3 2 1 7  5 4 7 1  6 7 4 2  1 2 4 7</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">4 8 12 16 20</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">10 10 10 10 10</DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
"""

TRIANGLE_ONLY = """# vtk DataFile Version 3.0
ptrender test: no 3-D cells
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 3 float
0 0 0  1 0 0  0 1 0
CELLS 1 4
3 0 1 2
CELL_TYPES 1
5
POINT_DATA 3
SCALARS temperature float 1
LOOKUP_TABLE default
0 0.5 1
"""

POLYDATA = """<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <Piece NumberOfPoints="3" NumberOfVerts="0" NumberOfLines="0" NumberOfStrips="0" NumberOfPolys="1">
      <Points>
        <DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0</DataArray>
      </Points>
      <Polys>
        <DataArray type="Int32" Name="connectivity" format="ascii">0 1 2</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">3</DataArray>
      </Polys>
    </Piece>
  </PolyData>
</VTKFile>
"""

GOOD_TF = {
    "color": [[0.0, 0.0, 0.0, 0.5], [0.5, 1.0, 0.3, 0.0], [1.0, 1.0, 1.0, 1.0]],
    "opacity": [[0.0, 0.0], [0.1, 0.0], [1.0, 0.8]],
    "unit_distance": 0.1,
    "background": [0.2, 0.3, 0.4],
}

# The built-in scene's domain is [-1, 1] x [-1, 1] x [-0.44, 0.44].
GOOD_CAMERA = {
    "position": [0.0, -4.0, 3.0],
    "focal_point": [0.0, 0.0, 0.0],
    "view_up": [0.0, 0.0, 1.0],
    "view_angle": 30.0,
    "parallel_projection": True,
    "parallel_scale": 1.2,
    "clipping_range": [1.0, 10.0],
}


class Context(RunContext):
    def __init__(self, exe, folder, data_dir):
        super().__init__(exe, folder)
        self.data_dir = data_dir

    def data(self, name):
        path = os.path.join(self.data_dir, name)
        if not os.path.isfile(path):
            print("SKIP: %s is absent (set PT_DATA_DIR or provide ../shared/data)" % path)
            sys.exit(SKIP)
        return path

    def expect_error(self, args, *words, status=2):
        """Exit `status` and exactly one stderr line, "ptrender: error: ..." with every word."""
        proc = self.run(*args)
        check(proc.returncode == status,
              "expected exit status %d, got %d" % (status, proc.returncode))
        lines = [line for line in proc.stderr.splitlines() if line.strip()]
        check(len(lines) == 1, "expected one line on stderr, got %d" % len(lines))
        check(lines[0].startswith("ptrender: error: "),
              "stderr does not start with 'ptrender: error: ': %r" % lines[0])
        for word in words:
            check(word in lines[0], "stderr line lacks %r" % word)
        return lines[0]

    def expect_success(self, args):
        proc = self.run(*args)
        check(proc.returncode == 0, "expected exit status 0, got %d" % proc.returncode)
        check("error" not in proc.stderr, "an error on stderr")
        return proc

    def render(self, *args, size=(128, 96), background=None):
        """Renders with --raw, returns (process, raw image). Checks the .npy."""
        raw = self.path("raw-%d.npy" % len(os.listdir(self.dir)))
        proc = self.expect_success(list(args) + ["--size", size[0], size[1], "--raw", raw,
                                                 "--output", raw[:-4] + ".png"])
        image = load_mapper_npy(raw, size)
        if background is not None:
            check_not_background(image, background)
        return proc, image


def load_mapper_npy(path, size):
    """The --raw of a mapper's frame: its float image of the volume composited over the
    background in float, so RGB in [0, 1] (to float rounding) and A the volume's opacity
    in [0, 1] (no longer 1 everywhere: that was the opaque 8-bit window)."""
    image = load_npy(path, size)
    eps = 1e-6
    check(image[..., :3].min() >= -eps and image[..., :3].max() <= 1 + eps,
          "raw RGB outside [0, 1]")
    check(image[..., 3].min() >= -eps and image[..., 3].max() <= 1 + eps,
          "raw alpha outside [0, 1]")
    return image


def check_not_background(image, background, fraction=0.005):
    diff = np.abs(image[..., :3] - np.asarray(background, dtype=np.float32)).max(axis=2)
    covered = float(np.mean(diff > 4.0 / 255.0))
    print("pixels differing from the background: %.2f%%" % (100 * covered))
    check(covered >= fraction,
          "the image is (almost) only background: %.3f%% of the pixels differ" % (100 * covered))


# --- failures --------------------------------------------------------------

def case_help(c):
    proc = c.run("--help")
    check(proc.returncode == 0, "--help must exit 0")
    check(proc.stdout.startswith("usage: ptrender"), "--help must print the usage first")
    for option in ("--input", "--scalar", "--tf", "--camera", "--size", "--method", "--output",
                   "--raw", "--frames", "--interactive", "--background-grid", "--integration",
                   "--opacity-model", "--grid-bars", "--grid-bars-width", "--grid-bars-color"):
        check(option in proc.stdout, "--help does not mention " + option)
    check(proc.stderr == "", "--help wrote to stderr")


def case_unknown_option(c):
    c.expect_error(["--frobnicate"], "unknown option '--frobnicate'", "usage: ptrender")


def case_missing_option_value(c):
    c.expect_error(["--tf"], "--tf needs", "usage: ptrender")


def case_missing_input(c):
    c.expect_error(["--input", c.path("does-not-exist.vtu")], "does-not-exist.vtu", "no such file")


def case_unknown_extension(c):
    c.expect_error(["--input", c.write("mesh.xyz", "1 2 3\n")], "mesh.xyz", "unknown file type")


def case_polydata_input(c):
    c.expect_error(["--input", c.write("surface.vtp", POLYDATA)], "surface.vtp", "not a volume")


def case_malformed_vtu(c):
    c.expect_error(["--input", c.write("broken.vtu", "<VTKFile type='Unstruct")], "broken.vtu")


def case_malformed_vtk(c):
    c.expect_error(["--input", c.write("broken.vtk", "garbage\n")], "broken.vtk")


def case_legacy_cells_overflow(c):
    """Cell sections whose cells do not fit their declared size (VTK's legacy
    reader would write past its buffer): found as the reader finds them, by
    the keyword's first letters in any case, and in binary files too."""
    header = "# vtk DataFile Version 3.0\nbad cells\nASCII\nDATASET UNSTRUCTURED_GRID\n"
    points = "POINTS 5 float\n0 0 0 1 0 0 0 1 0 0 0 1 1 1 1\n"
    cells = " 2 4\n4 0 1 2 3\n4 1 2 3 4\nCELL_TYPES 2\n10 10\n"
    for keyword in ("CELLS", "cells", "CELLSd"):
        mesh = c.write("overflow-%s.vtk" % keyword, header + points + keyword + cells)
        c.expect_error(["--input", mesh], "CELLS 2 4", "does not fit")
    mesh = c.write("short.vtk", header + points + "CELLS 2 12\n4 0 1 2 3\n4 1 2 3 4\n"
                   "CELL_TYPES 2\n10 10\n")
    c.expect_error(["--input", mesh], "CELLS 2 12", "hold 10 numbers")
    # Fewer cell types than cells: the reader would look types up past its array.
    mesh = c.write("types.vtk", header + points + "CELLS 2 10\n4 0 1 2 3\n4 1 2 3 4\n"
                   "CELL_TYPES 1\n10\n")
    c.expect_error(["--input", mesh], "CELLS declares 2 cells, CELL_TYPES 1")
    for name, counts in (("good", (4, 4)), ("bad", (4, 9))):
        path = c.path("binary-%s.vtk" % name)
        with open(path, "wb") as f:
            f.write(binary_cube(counts))
        if name == "good":
            c.render("--input", path, background=(0, 0, 0))
        else:
            c.expect_error(["--input", path], "CELLS 2 10", "cell 1 does not fit")


def case_declared_sizes(c):
    """Counts a file declares but cannot hold: ParaView 5.11's VTK aborts when
    it cannot allocate for them, so each gets one clear line before any read."""
    legacy = TINY_MESH
    for old, new, words in (
            ("POINTS 8", "POINTS 100000000000", ["POINTS 100000000000"]),
            ("SCALARS temperature float 1", "SCALARS temperature float 1000000000",
             ["SCALARS temperature with 1000000000 components"]),
            ("POINT_DATA 8", "POINT_DATA 8\nFIELD f 1\nbig 1000000 1000000 float\n1\n"
             "POINT_DATA 8", ["array big of 1000000 x 1000000"])):
        check(old in legacy, "TINY_MESH lacks %r" % old)
        mesh = c.write("legacy-%d.vtk" % len(words[0]), legacy.replace(old, new))
        c.expect_error(["--input", mesh], "more than the file", *words)
    xml = TINY_VTU
    for old, new, words in (
            ('NumberOfPoints="8"', 'NumberOfPoints="100000000000"',
             ["NumberOfPoints 100000000000"]),
            ('NumberOfComponents="3"', 'NumberOfComponents="1000000000"',
             ["NumberOfComponents 1000000000"]),
            (">4 8 12 16 20<", ">4 8 12 16 2000000000000<", ["offset 2000000000000"])):
        check(old in xml, "TINY_VTU lacks %r" % old)
        mesh = c.write("xml-%d.vtu" % len(words[0]), xml.replace(old, new))
        c.expect_error(["--input", mesh], "more than the file", *words)
    c.render("--input", c.write("cube.vtu", xml), background=(0, 0, 0))


def case_legacy_field_errors(c):
    """Reader errors after which VTK 9.2's legacy readers would crash (a FIELD
    section that does not parse: ReadFieldData returns null and the reader
    deletes it): the first reader error ends the read, one line."""
    header = "# vtk DataFile Version 3.0\nfield\nASCII\nDATASET %s\n"
    for dataset, body in (("UNSTRUCTURED_GRID", "FIELD f x\n"),
                          ("STRUCTURED_GRID", "DIMENSIONS 2 2 2\nFIELD f x\n"),
                          ("POLYDATA", "FIELD f x\n")):
        mesh = c.write("field-%s.vtk" % dataset, header % dataset + body)
        c.expect_error(["--input", mesh], "Cannot read field header")
    # Points that run into a word VTK would go on to read as a FIELD keyword
    # ("field0p0"): the points' short read ends it.
    mesh = c.write("points-field.vtk", header % "UNSTRUCTURED_GRID" +
                   "POINTS 8 float\n0 0 0 1 field0p0 0 1 0\n")
    c.expect_error(["--input", mesh], "Error reading ascii data")
    # A data type VTK does not know, in an array of a valid FIELD header.
    mesh = c.write("field-type.vtk", header % "UNSTRUCTURED_GRID" +
                   "FIELD f 1\narr 1 1 nonsense\n1\n")
    c.expect_error(["--input", mesh], "Unsupported data type: nonsense")
    # Fewer values than declared: VTK only warns and keeps the array with the
    # rest never written, which would render memory's contents.
    old = "0 0.2 0.2 0.5 0.2 0.5 0.5 1\n"
    check(TINY_MESH.endswith(old), "TINY_MESH does not end with its scalars")
    mesh = c.write("truncated.vtk", TINY_MESH[:-len(old)] + "0 0.2 0.2\n")
    c.expect_error(["--input", mesh], "Error reading ascii data")
    # Field data at the data set's level still reads (ParaView writes its
    # TimeValue so).
    timed = TINY_MESH.replace("DATASET UNSTRUCTURED_GRID\n", "DATASET UNSTRUCTURED_GRID\n"
                              "FIELD FieldData 1\nTimeValue 1 1 double\n2.5\n")
    check(timed != TINY_MESH, "TINY_MESH lacks its DATASET line")
    c.render("--input", c.write("timed.vtk", timed), background=(0, 0, 0))


# A unit cube as one polyhedron: 6 faces, each a count and its 4 ids.
CUBE_FACES = [6, 4, 0, 2, 3, 1, 4, 4, 5, 7, 6, 4, 0, 1, 5, 4, 4, 2, 6, 7, 3, 4, 0, 4, 6, 2,
              4, 1, 3, 7, 5]
CUBE_CORNERS = "0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1"


def polyhedron_vtk(stream, version="3.0"):
    """The cube as one VTK_POLYHEDRON cell of ids `stream`, legacy ASCII."""
    head = ("# vtk DataFile Version %s\npolyhedron\nASCII\nDATASET UNSTRUCTURED_GRID\n"
            "POINTS 8 float\n%s\n" % (version, CUBE_CORNERS))
    ids = " ".join(map(str, stream))
    if version.startswith("5"):
        cells = ("CELLS 2 %d\nOFFSETS vtktypeint64\n0 %d\nCONNECTIVITY vtktypeint64\n%s\n"
                 % (len(stream), len(stream), ids))
    else:
        cells = "CELLS 1 %d\n%d %s\n" % (len(stream) + 1, len(stream), ids)
    return (head + cells + "CELL_TYPES 1\n42\nPOINT_DATA 8\nSCALARS s float 1\n"
            "LOOKUP_TABLE default\n0 0.1 0.2 0.3 0.4 0.5 0.6 1\n")


def polyhedron_vtu(faces, faceoffset):
    """The cube as one VTK_POLYHEDRON cell in VTK XML, faces inline in ASCII."""
    return ("""<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <UnstructuredGrid>
    <Piece NumberOfPoints="8" NumberOfCells="1">
      <PointData Scalars="s">
        <DataArray type="Float32" Name="s" format="ascii">0 0.1 0.2 0.3 0.4 0.5 0.6 1</DataArray>
      </PointData>
      <Points>
        <DataArray type="Float32" NumberOfComponents="3" format="ascii">%s</DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3 4 5 6 7</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">8</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">42</DataArray>
        <DataArray type="Int64" Name="faces" format="ascii">%s</DataArray>
        <DataArray type="Int64" Name="faceoffsets" format="ascii">%d</DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
""" % (CUBE_CORNERS, " ".join(map(str, faces)), faceoffset))


def case_polyhedra(c):
    """Polyhedra whose face streams do not fit their ids: VTK walks them with
    no bound (ptrender segfaulted on each of these), so each is one line;
    the same cube with a good stream renders in every layout."""
    for version in ("3.0", "5.1"):
        good = c.write("poly-%s.vtk" % version, polyhedron_vtk(CUBE_FACES, version))
        c.render("--input", good, background=(0, 0, 0))
        # Six faces declared, the first of 400 points.
        bad = c.write("poly-bad-%s.vtk" % version,
                      polyhedron_vtk([6, 400] + CUBE_FACES[2:], version))
        c.expect_error(["--input", bad], "cell 0 is a polyhedron", "face stream")
    empty = c.write("poly-empty.vtk", polyhedron_vtk([]))  # no ids at all
    c.expect_error(["--input", empty], "cell 0 is a polyhedron")
    rising = c.write("poly-offsets.vtk", polyhedron_vtk(CUBE_FACES, "5.1").replace(
        "\n0 31\n", "\n0 4000\n"))
    c.expect_error(["--input", rising], "OFFSETS 0 4000", "do not rise")
    c.render("--input", c.write("poly.vtu", polyhedron_vtu(CUBE_FACES, 31)),
             background=(0, 0, 0))
    for name, faces in (("faces", [600000000] + CUBE_FACES[1:]),
                        ("points", [6, 4000000000] + CUBE_FACES[2:])):
        bad = c.write("poly-%s.vtu" % name, polyhedron_vtu(faces, 31))
        c.expect_error(["--input", bad], "cell 0 is a polyhedron", "run past the 31 values")
    # A polyhedron without faces (face offset -1): its cell is invalid, not read
    # before the faces array.
    c.expect_error(["--input", c.write("poly-nofaces.vtu", polyhedron_vtu(CUBE_FACES, -1))],
                   "Invalid cell 0", status=1)


def case_referenced_files(c):
    """The pieces a .pvtu names and the data sets a .vtm names are checked as
    the file itself is: VTK reads them unchecked."""
    c.write("piece.vtu", TINY_VTU)
    c.write("piece-bad.vtu", TINY_VTU.replace('NumberOfPoints="8"',
                                              'NumberOfPoints="100000000000"'))
    pvtu = """<?xml version="1.0"?>
<VTKFile type="PUnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <PUnstructuredGrid GhostLevel="0">
    <PPointData Scalars="temperature">
      <PDataArray type="Float32" Name="temperature"/>
    </PPointData>
    <PPoints>
      <PDataArray type="Float32" NumberOfComponents="3"/>
    </PPoints>
    <Piece Source="%s"/>
  </PUnstructuredGrid>
</VTKFile>
"""
    vtm = """<?xml version="1.0"?>
<VTKFile type="vtkMultiBlockDataSet" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <vtkMultiBlockDataSet>
    <DataSet index="0" file="%s"/>
  </vtkMultiBlockDataSet>
</VTKFile>
"""
    c.render("--input", c.write("good.pvtu", pvtu % "piece.vtu"), background=(0, 0, 0))
    c.render("--input", c.write("good.vtm", vtm % "piece.vtu"), background=(0, 0, 0))
    for name, text in (("bad.pvtu", pvtu % "piece-bad.vtu"), ("bad.vtm", vtm % "piece-bad.vtu"),
                       ("nested.vtm", vtm % "bad.pvtu")):
        c.expect_error(["--input", c.write(name, text)], "piece-bad.vtu",
                       "NumberOfPoints 100000000000", "more than the file")


def binary_cube(counts):
    """Two tetrahedra in a binary legacy file; `counts` are the cells' point counts."""
    be = ">"
    out = [b"# vtk DataFile Version 3.0\nbinary cells\nBINARY\nDATASET UNSTRUCTURED_GRID\n",
           b"POINTS 5 float\n",
           struct.pack(be + "15f", 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1),
           b"\nCELLS 2 10\n",
           struct.pack(be + "10i", counts[0], 0, 1, 2, 3, counts[1], 1, 2, 3, 4),
           b"\nCELL_TYPES 2\n", struct.pack(be + "2i", 10, 10),
           b"\nPOINT_DATA 5\nSCALARS temperature float 1\nLOOKUP_TABLE default\n",
           struct.pack(be + "5f", 0, 0.25, 0.5, 0.75, 1), b"\n"]
    return b"".join(out)


def case_bad_exodus(c):
    c.expect_error(["--input", c.write("broken.ex2", "not exodus")], "broken.ex2", "not an Exodus")


def case_unknown_scalar(c):
    mesh = c.write("cube.vtk", TINY_MESH)
    c.expect_error(["--input", mesh, "--scalar", "nope"], "no array 'nope'", "temperature")


def case_bad_component(c):
    mesh = c.write("cube.vtk", TINY_MESH)
    c.expect_error(["--input", mesh, "--component", "2"], "component", "temperature")


def tf_error(c, text, *words):
    c.expect_error(["--tf", c.write("tf.json", text)], "tf.json: ", *words)


def case_tf_missing_file(c):
    c.expect_error(["--tf", c.path("absent-tf.json")], "absent-tf.json", "cannot open")


def case_tf_syntax(c):
    tf_error(c, '{"color": [[0, 1, 1, 1]], "opacity": [[0, 0.5]', "invalid JSON")


def case_tf_not_object(c):
    tf_error(c, "[1, 2, 3]", "JSON object")


def case_tf_color_shape(c):
    tf = dict(GOOD_TF, color=[[0, 1, 1]])
    tf_error(c, json.dumps(tf), "color must be a list of [s, r, g, b]")


def case_tf_opacity_unsorted(c):
    tf = dict(GOOD_TF, opacity=[[1, 0.5], [0, 0.1]])
    tf_error(c, json.dumps(tf), "opacity must be sorted by s")


def case_tf_value_range(c):
    tf = dict(GOOD_TF, opacity=[[0, 0.0], [1, 1.5]])
    tf_error(c, json.dumps(tf), "opacity", "[0, 1]")


def case_tf_missing_unit_distance(c):
    tf = dict(GOOD_TF)
    del tf["unit_distance"]
    tf_error(c, json.dumps(tf), "missing \"unit_distance\"")


def case_tf_unit_distance_type(c):
    tf = dict(GOOD_TF, unit_distance="0.1")
    tf_error(c, json.dumps(tf), "unit_distance must be a number")


def case_tf_bad_opacity_model(c):
    tf = dict(GOOD_TF, opacity_model="quadratic")
    tf_error(c, json.dumps(tf), "opacity_model")


def camera_error(c, text, *words):
    c.expect_error(["--camera", c.write("camera.json", text)], "camera.json: ", *words)


def case_camera_syntax(c):
    camera_error(c, '{"position": [0, 0, 5], "focal_point": [0, 0, 0],,}', "invalid JSON")


def case_camera_position_type(c):
    camera_error(c, json.dumps(dict(GOOD_CAMERA, position="far away")),
                 "position must be a list of 3 numbers")


def case_camera_missing_view_up(c):
    cam = dict(GOOD_CAMERA)
    del cam["view_up"]
    camera_error(c, json.dumps(cam), "missing \"view_up\"")


def case_camera_view_angle_range(c):
    camera_error(c, json.dumps(dict(GOOD_CAMERA, parallel_projection=False, view_angle=200)),
                 "view_angle")


def case_camera_view_up_parallel(c):
    camera_error(c, json.dumps(dict(GOOD_CAMERA, view_up=[0, -4, 3])), "view_up")


def case_camera_clipping_range(c):
    camera_error(c, json.dumps(dict(GOOD_CAMERA, clipping_range=[5, 1])), "clipping_range")


def case_unknown_method(c):
    c.expect_error(["--method", "fancy"], "unknown method 'fancy'", "classic")


def case_unknown_sort(c):
    c.expect_error(["--sort", "bubble"], "unknown ordering 'bubble'", "mpvo")


def case_bad_size_zero(c):
    c.expect_error(["--size", "0", "100"], "--size")


def case_bad_size_text(c):
    c.expect_error(["--size", "wide", "100"], "--size", "wide")


def case_bad_size_missing(c):
    c.expect_error(["--size", "100"], "--size")


def case_bad_integration(c):
    c.expect_error(["--integration", "cubic"], "--integration", "cubic")


def case_bad_opacity_model(c):
    c.expect_error(["--opacity-model", "foo"], "--opacity-model", "foo")


def case_bad_frames(c):
    c.expect_error(["--frames", "0"], "--frames")


def case_bad_interactive(c):
    c.expect_error(["--frames", 2, "--interactive", "0.5"], "--interactive", "'0.5'")
    c.expect_error(["--frames", 2, "--interactive", "fast"], "--interactive", "'fast'")
    c.expect_error(["--interactive", 10], "--interactive needs --frames")
    c.expect_error(["--frames", 2, "--method", "reference", "--interactive"], "--interactive",
                   "reference")


def case_bad_grid_bars(c):
    c.expect_error(["--grid-bars", "-1"], "--grid-bars", "'-1'")
    c.expect_error(["--grid-bars", "101"], "--grid-bars", "'101'")
    c.expect_error(["--grid-bars", "two"], "--grid-bars", "'two'")
    c.expect_error(["--grid-bars-width", "0"], "--grid-bars-width", "'0'")
    c.expect_error(["--grid-bars-width", "1.5"], "--grid-bars-width", "'1.5'")
    c.expect_error(["--grid-bars-color", 1, 0.5, 2], "--grid-bars-color", "'1 0.5 2'")
    c.expect_error(["--grid-bars-color", 1, 0.5], "--grid-bars-color")
    c.expect_error(["--grid-bars", 2, "--method", "reference"], "--grid-bars", "reference")


def case_output_directory_missing(c):
    c.expect_error(["--output", c.path("no-such-dir/out.png")], "no-such-dir", "does not exist")


# --- rendering -------------------------------------------------------------

def case_no_3d_cells(c):
    c.expect_error(["--input", c.write("triangle.vtk", TRIANGLE_ONLY)], "triangle.vtk",
                   "no 3-D cells")


def case_default_scene(c):
    proc = c.expect_success(["--size", 200, 150, "--raw", "star.npy"])
    out = proc.stdout
    check("71680 tetrahedra" in out, "stdout does not report the 71680 tetrahedra")
    for word in ("read", "tetrahedralize", "first frame", "sort", "classify+decompose", "draw",
                 "wrote ptrender.png", "wrote star.npy"):
        check(word in out, "stdout does not report %r" % word)
    check(proc.stderr == "", "stderr is not empty")
    png = load_png(c.path("ptrender.png"))
    check(png.shape == (150, 200, 3), "PNG shape %s" % (png.shape,))
    raw = load_mapper_npy(c.path("star.npy"), (200, 150))
    # Over black the window stores the float buffer rounded to 8 bits.
    check(np.abs(raw[..., :3] * 255.0 - png.astype(np.float32)).max() <= 0.51,
          "--raw and the PNG disagree")
    alpha = raw[..., 3]
    check(alpha.max() > 0.05 and alpha.min() == 0.0, "raw alpha is not the volume's opacity "
          "(max %g, min %g)" % (alpha.max(), alpha.min()))
    check_not_background(raw, (0, 0, 0), fraction=0.02)


def case_interactive_frames(c):
    """--interactive: the orbit as a drag (the window asking for 1000 frames a second, far more
    than any frame here takes: the mapper raises its image sample distance to the maximum, 10),
    then as still frames (distance 1, the full image). Without a value the rate is 10."""
    proc = c.expect_success(["--frames", 3, "--size", 160, 120, "--interactive", 1000,
                             "--output", "interactive.png"])
    lines = [line for line in proc.stdout.splitlines() if line.strip()]
    check(len(lines) == 1, "stdout must hold exactly the JSON line, got %d lines" % len(lines))
    doc = json.loads(lines[0])
    check(doc.get("frames") == 3 and doc.get("image_sample_distance") == 1.0,
          "the still frames: 3 at distance 1 (got %r, %r)" % (doc.get("frames"),
                                                            doc.get("image_sample_distance")))
    drag = doc.get("interactive", {})
    check(drag.get("desired_update_rate") == 1000 and drag.get("frames") == 3,
          "interactive: rate 1000, 3 frames (got %r)" % drag)
    check(0 < drag.get("allocated_s", 0) <= 1e-3, "interactive: allocated_s %r" % drag.get("allocated_s"))
    distance = drag.get("image_sample_distance", {})
    check(distance.get("max") == 10.0 and distance.get("last") == 10.0,
          "interactive: the distance rose to the maximum, 10 (got %r)" % distance)
    check(drag.get("image_size") == [16, 12], "interactive: the last frame drew 16 x 12 pixels, got %r"
          % drag.get("image_size"))
    for key in ("sort", "classify_decompose", "draw", "total"):
        value = drag.get("median_s", {}).get(key)
        check(isinstance(value, (int, float)) and value >= 0, "interactive median_s.%s is %r"
              % (key, value))
    # The first frame (the PNG) is a still one: the full image.
    check_not_background(load_png(c.path("interactive.png")).astype(np.float32) / 255.0, (0, 0, 0),
                         fraction=0.02)
    proc = c.expect_success(["--frames", 1, "--size", 64, 48, "--interactive"])
    doc = json.loads(proc.stdout.strip())
    check(doc.get("interactive", {}).get("desired_update_rate") == 10,
          "--interactive alone asks for 10 frames a second, got %r" % doc.get("interactive"))
    proc = c.expect_success(["--frames", 1, "--size", 64, 48])
    check("interactive" not in json.loads(proc.stdout.strip()), "without --interactive, no drag")


def case_frames(c):
    proc = c.expect_success(["--frames", 3, "--size", 128, 96, "--output", "frames.png"])
    lines = [line for line in proc.stdout.splitlines() if line.strip()]
    check(len(lines) == 1, "stdout must hold exactly the JSON line, got %d lines" % len(lines))
    doc = json.loads(lines[0])
    for key in ("frames", "tetrahedra", "median_s", "method", "size"):
        check(key in doc, "JSON lacks %r" % key)
    check(doc["frames"] == 3, "frames is %r" % doc["frames"])
    check(doc["tetrahedra"] == 71680, "tetrahedra is %r" % doc["tetrahedra"])
    check(doc["method"] == "classic", "method is %r" % doc["method"])
    check(doc["size"] == [128, 96], "size is %r" % doc["size"])
    for key in ("sort", "classify_decompose", "draw", "total"):
        value = doc["median_s"].get(key)
        check(isinstance(value, (int, float)) and value >= 0, "median_s.%s is %r" % (key, value))
    check(doc["median_s"]["total"] > 0, "median total time is 0")
    check(doc.get("triangles", 1) > 0, "no triangles drawn")
    # The ordering asked for and used, and the cells that were not drawn.
    check(doc.get("ordering") == "automatic", "ordering is %r" % doc.get("ordering"))
    check(doc.get("ordering_used") == "mpvo", "the convex built-in mesh is drawn in MPVO order, got %r"
          % doc.get("ordering_used"))
    skipped = doc.get("cells_not_drawn", {})
    for key in ("transparent", "outside_view", "behind_eye", "degenerate"):
        check(isinstance(skipped.get(key), int) and skipped[key] >= 0, "cells_not_drawn.%s is %r"
              % (key, skipped.get(key)))
    check(skipped.get("transparent", 0) > 0, "the built-in scene has cells of zero opacity")
    check(doc.get("cells_in_cycles") == 0, "cells_in_cycles is %r" % doc.get("cells_in_cycles"))
    for ordering in ("centroid", "mpvo", "order-independent"):
        proc = c.expect_success(["--frames", 1, "--size", 64, 48, "--sort", ordering,
                                 "--output", "frames-%s.png" % ordering])
        doc = json.loads([line for line in proc.stdout.splitlines() if line.strip()][0])
        check(doc.get("ordering_used") == ordering, "--sort %s used %r" % (ordering, doc.get("ordering_used")))


def case_save_and_reload_scene(c):
    _, first = c.render("--save-tf", "saved-tf.json", "--save-camera", "saved-camera.json",
                        background=(0, 0, 0))
    with open(c.path("saved-tf.json")) as f:
        tf = json.load(f)
    with open(c.path("saved-camera.json")) as f:
        camera = json.load(f)
    for key in ("color", "opacity", "unit_distance", "background"):
        check(key in tf, "saved tf.json lacks %r" % key)
    for key in ("position", "focal_point", "view_up", "view_angle", "parallel_projection",
                "parallel_scale", "clipping_range"):
        check(key in camera, "saved camera.json lacks %r" % key)
    _, second = c.render("--tf", "saved-tf.json", "--camera", "saved-camera.json")
    diff = float(np.abs(first - second).max())
    print("largest difference after reloading the saved scene: %g" % diff)
    check(diff <= 1.0 / 255.0 + 1e-6, "the saved scene renders differently")


def case_scene_files(c):
    tf = c.write_json("tf.json", GOOD_TF)
    camera = c.write_json("camera.json", GOOD_CAMERA)
    _, image = c.render("--tf", tf, "--camera", camera, background=GOOD_TF["background"])
    corner = image[0, 0, :3]
    check(np.abs(corner - np.asarray(GOOD_TF["background"])).max() <= 1.0 / 255.0 + 1e-6,
          "the corner pixel %s is not tf.json's background" % corner)
    # clipping_range omitted and perspective: the range is reset to the data.
    camera2 = dict(GOOD_CAMERA, parallel_projection=False)
    del camera2["clipping_range"]
    c.render("--tf", tf, "--camera", c.write_json("camera2.json", camera2),
             background=GOOD_TF["background"])


def case_opacity_model_option(c):
    _, vtk_model = c.render(background=(0, 0, 0))
    _, linear_tau = c.render("--opacity-model", "linear-tau", background=(0, 0, 0))
    check(np.abs(vtk_model - linear_tau).max() > 4.0 / 255.0,
          "--opacity-model linear-tau changed nothing")
    tf = c.write_json("tf.json", dict(GOOD_TF, opacity_model="linear-tau"))
    _, from_file = c.render("--tf", tf, background=GOOD_TF["background"])
    _, overridden = c.render("--tf", tf, "--opacity-model", "vtk",
                             background=GOOD_TF["background"])
    check(np.abs(from_file - overridden).max() > 4.0 / 255.0,
          "--opacity-model does not override tf.json's opacity_model")
    c.render("--integration", "linear", background=(0, 0, 0))


def case_method_names(c):
    """Every method the mapper names renders; --frames reports it."""
    names = c.expect_error(["--method", "no-such-method"], "known: ")
    methods = names.split("known: ")[1].rstrip(")").split(", ")
    check("classic" in methods, "classic is not among the known methods %s" % methods)
    for method in methods:
        c.render("--method", method, size=(96, 72), background=(0, 0, 0))


def case_background_grid(c):
    tf = c.write_json("transparent.json", TRANSPARENT_TF)
    w, h = 100, 70
    _, image = c.render("--tf", tf, "--background-grid", size=(w, h))
    rows = (np.arange(h) % 32 == 16)[:, None]
    cols = (np.arange(w) % 32 == 16)[None, :]
    expected = np.where(rows | cols, 1.0, 0.0).astype(np.float32)
    for k in range(3):
        bad = int(np.count_nonzero(np.abs(image[..., k] - expected) > 1.0 / 255.0))
        check(bad == 0, "%d pixels of channel %d are not the grid" % (bad, k))
    # and with the volume in front of it
    c.render("--background-grid", size=(w, h), background=(0, 0, 0))


def case_grid_bars(c):
    """--grid-bars N draws the bars over the volume in the PNG, the volume ending at them in
    --raw; --grid-bars 0 is the image without the option, bit for bit; --frames reports it."""
    w, h = 160, 120
    for method in ("classic", "exact"):
        common = ["--method", method, "--size", w, h]
        c.expect_success(common + ["--output", "plain-%s.png" % method,
                                   "--raw", "plain-%s.npy" % method])
        c.expect_success(common + ["--grid-bars", 0, "--output", "zero-%s.png" % method,
                                   "--raw", "zero-%s.npy" % method])
        proc = c.expect_success(common + ["--grid-bars", 2, "--grid-bars-width", 0.01,
                                          "--grid-bars-color", 1, 0, 0,
                                          "--output", "bars-%s.png" % method,
                                          "--raw", "bars-%s.npy" % method])
        check("grid bars: 2 planes per axis" in proc.stdout,
              "%s: the first frame's report does not name the grid bars" % method)
        plain, zero, bars = (load_png(c.path("%s-%s.png" % (k, method)))
                             for k in ("plain", "zero", "bars"))
        check(np.array_equal(plain, zero), "%s: --grid-bars 0 changed the PNG" % method)
        check(np.array_equal(load_npy(c.path("plain-%s.npy" % method), (w, h)),
                              load_npy(c.path("zero-%s.npy" % method), (w, h))),
              "%s: --grid-bars 0 changed --raw" % method)
        # Red bars, lit: red well above green and blue where they show.
        red = (bars[..., 0].astype(int) > 60) & (bars[..., 1] < 10) & (bars[..., 2] < 10)
        print("%s: %d red bar pixels" % (method, int(red.sum())))
        check(red.sum() > 0.02 * w * h, "%s: the red bars do not show in the PNG" % method)
        check(not np.any(red & (plain[..., 0].astype(int) > 60) & (plain[..., 1] < 10)),
              "the plain image has no such pixels")
        # --raw: the volume alone, ending at the bars: nowhere more opaque than without them.
        raw_plain = load_npy(c.path("plain-%s.npy" % method), (w, h))
        raw_bars = load_npy(c.path("bars-%s.npy" % method), (w, h))
        check(np.all(raw_bars[..., 3] <= raw_plain[..., 3] + 1e-6),
              "%s: --raw with bars is somewhere more opaque than without" % method)
        check(np.count_nonzero(raw_bars[..., 3] < raw_plain[..., 3] - 1e-3) > 50,
              "%s: the bars cut no volume in --raw" % method)
    proc = c.expect_success(["--frames", 1, "--size", 64, 48, "--grid-bars", 3,
                             "--output", "frames-bars.png"])
    doc = json.loads([line for line in proc.stdout.splitlines() if line.strip()][0])
    check(doc.get("grid_bars") == 3, "--frames reports grid_bars %r" % doc.get("grid_bars"))


def case_cell_scalars(c):
    mesh = c.write("cells.vtk", CUBE_CELL_SCALARS)
    proc, _ = c.render("--input", mesh, background=(0, 0, 0))
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    check(len(lines) == 1 and lines[0].startswith("ptrender: note: ") and "cell data" in lines[0],
          "expected one note about cell data on stderr")


def case_tiny_mesh(c):
    mesh = c.write("cube.vtk", TINY_MESH)
    proc, _ = c.render("--input", mesh, background=(0, 0, 0))
    check("5 tetrahedra" in proc.stdout, "stdout does not report 5 tetrahedra")
    # Names that start like a cell section's keyword are not sections.
    named = c.write("named.vtk", TINY_MESH.replace("temperature", "cells_per_rank"))
    c.render("--input", named, "--scalar", "cells_per_rank", background=(0, 0, 0))
    c.render("--input", mesh, "--scalar", "temperature", "--frames", 2, background=(0, 0, 0))


# --- readers on ../shared/data ---------------------------------------------

def render_data(c, name, *args, cell_note=False):
    proc, _ = c.render("--input", c.data(name), *args, background=(0, 0, 0))
    has_note = "ptrender: note: " in proc.stderr
    check(has_note == cell_note, "cell-data note %s" % ("missing" if cell_note else "unexpected"))
    return proc


def case_data_legacy_tetra(c):
    render_data(c, "tetraMesh.vtk")


def case_data_legacy_hexahedra(c):
    render_data(c, "hexa.vtk")


def case_data_structured_grid(c):
    render_data(c, "office.binary.vtk", "--scalar", "scalars")


def case_data_image_legacy(c):
    render_data(c, "ironProt.vtk")


def case_data_image_xml(c):
    render_data(c, "isabel_02.vti")


def case_data_exodus(c):
    proc = render_data(c, "disk_out_ref.ex2", "--scalar", "Temp")
    check("vtkUnstructuredGrid" in proc.stdout, "the Exodus blocks were not merged")


def case_data_vtu_cell_array(c):
    render_data(c, "can.vtu", "--scalar", "EQPS", cell_note=True)


def case_data_quadratic_cell_only(c):
    render_data(c, "kiefer_quadratic_tets.vtu", cell_note=True)


def case_progress_bar(c):
    """A progress bar on a terminal only (PTRENDER_PROGRESS_DELAY=0: from the start)."""
    import pty
    env = dict(os.environ, PTRENDER_PROGRESS_DELAY="0")
    args = ["--method", "reference", "--size", 64, 48, "--output", c.path("bar.png")]
    # stderr a pipe (Context.run also checks that it holds no '\r').
    proc = c.run(*args, env=env)
    check(proc.returncode == 0 and proc.stderr == "", "stderr not empty without a terminal")
    # stderr a pseudo-terminal.
    master, slave = pty.openpty()
    cmd = [c.exe] + [str(a) for a in args]
    child = subprocess.Popen(cmd, cwd=c.dir, env=env, stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    seen = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:  # EIO: the child closed the terminal
            break
        if not chunk:
            break
        seen += chunk
    os.close(master)
    status = child.wait(timeout=280)
    print("terminal stderr: %r" % seen[:300])
    check(status == 0, "exit status %d on a terminal" % status)
    check(b"\rptrender: reference render [" in seen, "no progress bar on a terminal")
    check(seen.endswith(b"\r"), "the bar's line is not cleared at the end")
    check(seen.strip(b" \r").count(b"\n") == 0, "the bar added lines")


def peak_address_space(c, args):
    """Runs ptrender with these arguments, polling its /proc status: (exit status, VmPeak bytes)."""
    cmd = [c.exe] + [str(a) for a in args]
    print("$ " + " ".join(cmd))
    child = subprocess.Popen(cmd, cwd=c.dir, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    peak = 0
    while child.poll() is None:
        try:
            with open("/proc/%d/status" % child.pid) as f:
                for line in f:
                    if line.startswith("VmPeak:"):
                        peak = max(peak, int(line.split()[1]) * 1024)
        except (OSError, ValueError):
            pass
        time.sleep(0.01)
    return child.returncode, peak


def case_gl_out_of_memory(c):
    """OpenGL out of memory for real (issue #12 item 7): ptrender's address space limited
    (RLIMIT_AS) to what a run without the A-buffer peaks at plus 96 MiB, less than the
    A-buffer's first allocation (8 fragments a pixel, 32 bytes: 256 MiB at 1024 x 1024), so
    glBufferData fails with GL_OUT_OF_MEMORY. Exit status 1, one line naming it, no PNG; the
    same run without the limit succeeds."""
    if not sys.platform.startswith("linux"):
        print("SKIP: needs Linux's /proc and RLIMIT_AS")
        sys.exit(SKIP)
    if "ASAN_OPTIONS" in os.environ or "libasan" in os.environ.get("LD_PRELOAD", ""):
        # AddressSanitizer reserves terabytes of address space for its shadow.
        print("SKIP: RLIMIT_AS cannot be used under AddressSanitizer")
        sys.exit(SKIP)
    import resource

    size = ["--size", 1024, 1024]
    status, peak = peak_address_space(c, size + ["--sort", "mpvo", "--output", "probe.png"])
    check(status == 0 and peak > 0, "the probe run failed (status %d)" % status)
    limit = peak + 96 * 1024 * 1024
    print("probe peak %d MiB, limit %d MiB" % (peak >> 20, limit >> 20))

    def limited():
        resource.setrlimit(resource.RLIMIT_AS, (limit, resource.getrlimit(resource.RLIMIT_AS)[1]))

    args = size + ["--sort", "order-independent", "--output", "oom.png"]
    cmd = [c.exe] + [str(a) for a in args]
    print("$ (RLIMIT_AS %d MiB) %s" % (limit >> 20, " ".join(cmd)))
    proc = subprocess.run(cmd, cwd=c.dir, capture_output=True, text=True, timeout=280,
                          preexec_fn=limited)
    print("status %d\n--- stderr\n%s" % (proc.returncode, proc.stderr.rstrip()))
    check(proc.returncode == 1, "expected exit status 1, got %d" % proc.returncode)
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    check(len(lines) == 1, "expected one line on stderr, got %d" % len(lines))
    check(lines[0].startswith("ptrender: error: rendering failed: "),
          "stderr is not ptrender's rendering error: %r" % lines[0])
    for word in ("GL_OUT_OF_MEMORY", "A-buffer", "MiB"):
        check(word in lines[0], "stderr line lacks %r" % word)
    check(not os.path.exists(c.path("oom.png")), "a PNG was written for the failed frame")
    c.expect_success(args)
    check(os.path.exists(c.path("oom.png")), "no PNG without the limit")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ptrender", required=True)
    parser.add_argument("--output-dir", required=True)
    parser.add_argument("--data-dir", default="")
    parser.add_argument("case")
    args = parser.parse_args()
    test = globals().get("case_" + args.case)
    if test is None:
        print("unknown case %r" % args.case)
        return 1
    return run_case(test, args.output_dir, args.case,
                    lambda folder: Context(os.path.abspath(args.ptrender), folder, args.data_dir))


if __name__ == "__main__":
    sys.exit(main())
