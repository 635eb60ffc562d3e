"""What the two ptrender test drivers share (CommandLine/TestPTRender.py and
Accuracy/TestPTRenderReference.py): the five-tetrahedra cube, a transparent
transfer function, checks that raise Failure, a folder to run ptrender in,
readers for its --raw .npy and its PNG, and running one case.

Test code, imported by those drivers (they put Testing/ on sys.path).
"""
import json
import os
import shutil
import subprocess

import numpy as np

# A unit cube in the five tetrahedra of the paper's Figure 1 (legacy VTK
# POINTS, CELLS and CELL_TYPES sections; the data sections follow).
CUBE_POINTS = """POINTS 8 float
0 0 0  1 0 0  0 1 0  1 1 0  0 0 1  1 0 1  0 1 1  1 1 1
CELLS 5 25
4 0 1 2 4
4 3 2 1 7
4 5 4 7 1
4 6 7 4 2
4 1 2 4 7
CELL_TYPES 5
10 10 10 10 10
"""

# The cube with cell scalars only ("pressure", one value a tetrahedron).
CUBE_CELL_SCALARS = """# vtk DataFile Version 3.0
ptrender test: cell data only
ASCII
DATASET UNSTRUCTURED_GRID
""" + CUBE_POINTS + """CELL_DATA 5
SCALARS pressure float 1
LOOKUP_TABLE default
0 0.25 0.5 0.75 1
"""

# Zero opacity everywhere, over a grey background.
TRANSPARENT_TF = {
    "color": [[0.0, 1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0]],
    "opacity": [[0.0, 0.0], [1.0, 0.0]],
    "unit_distance": 1.0,
    "background": [0.5, 0.5, 0.5],
}


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


class Context:
    """ptrender and the folder a case runs it in (its working directory)."""

    def __init__(self, exe, folder):
        self.exe = exe
        self.dir = folder

    def path(self, name):
        return os.path.join(self.dir, name)

    def write(self, name, text):
        with open(self.path(name), "w") as f:
            f.write(text)
        return self.path(name)

    def write_json(self, name, doc):
        return self.write(name, json.dumps(doc))

    def run(self, *args, env=None):
        """ptrender with these arguments (and environment, default ours); prints its output."""
        cmd = [self.exe] + [str(a) for a in args]
        print("$ " + " ".join(cmd))
        # Bytes first: text mode would turn a progress bar's '\r' into '\n'.
        proc = subprocess.run(cmd, cwd=self.dir, capture_output=True, env=env, timeout=280)
        check(b"\r" not in proc.stderr,
              "a progress bar ('\\r') on stderr, which is not a terminal")
        proc.stdout = proc.stdout.decode()
        proc.stderr = proc.stderr.decode()
        print("status %d" % proc.returncode)
        if proc.stdout:
            print("--- stdout\n" + proc.stdout.rstrip())
        if proc.stderr:
            print("--- stderr\n" + proc.stderr.rstrip())
        return proc


def load_npy(path, size):
    """ptrender's --raw: checks the NPY v1.0 header byte for byte (float32,
    H x W x 4, finite), then loads it with numpy."""
    with open(path, "rb") as f:
        head = f.read(10)
        check(head[:6] == b"\x93NUMPY", "bad .npy magic")
        check(head[6:8] == b"\x01\x00", "not .npy version 1.0")
        header_len = head[8] | (head[9] << 8)
        header = f.read(header_len).decode("latin1")
    check((10 + header_len) % 64 == 0, ".npy header not padded to 64 bytes")
    check(header.endswith("\n"), ".npy header does not end with a newline")
    expected = "{'descr': '<f4', 'fortran_order': False, 'shape': (%d, %d, 4), }" % (size[1], size[0])
    check(header.rstrip() == expected, "unexpected .npy header %r" % header)
    image = np.load(path)
    w, h = size
    check(image.shape == (h, w, 4), "raw shape %s, want %s" % (image.shape, (h, w, 4)))
    check(image.dtype == np.float32, "raw dtype %s" % image.dtype)
    check(np.all(np.isfinite(image)), "raw has non-finite values")
    return image


def load_png(path):
    """The PNG's pixels as uint8, row 0 at the top; checks it was written."""
    from projectedtetra.images import read_png

    check(os.path.isfile(path), "%s was not written" % path)
    return read_png(path)


def run_case(case, output_dir, name, make_context):
    """Runs case(context) in output_dir/name, created afresh; the exit status."""
    folder = os.path.join(output_dir, name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    try:
        case(make_context(folder))
    except Failure as e:
        print("FAIL: %s" % e)
        return 1
    print("PASS")
    return 0
