#!/usr/bin/env python3
"""The install tree, used as a VTK user and a ParaView user would.

usage: TestInstall.py --build-dir BUILD --work-dir DIR [--plugin] [--ptrender]

1. cmake --install BUILD --prefix DIR/prefix;
2. the tree holds the CMake package (projectedtetra-config.cmake and its
   version file), the classes' and the pt:: algorithm headers, the
   libraries, the Python package with its __init__.py and its modules, and, when built,
   bin/ptrender and the ParaView plugin with its plugins XML; and no
   include/Python.h (it would shadow CPython's);
3. Downstream/ (a CMake project: find_package(projectedtetra), PT::Rendering)
   is configured and built against the prefix alone and renders one frame;
4. /usr/bin/python3 with PYTHONPATH = the installed site-packages only (no
   build tree on any path) imports projectedtetra and renders one frame, and
   its modules scene, compare and images work on it;
5. pvpython loads the installed plugin from PV_PLUGIN_PATH, no LoadPlugin;
6. the installed ptrender renders the built-in scene.
Run under a display (ctest runs under Xvfb). Exit status 0 pass, 1 fail.
"""
import argparse
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run(command, env=None, cwd=None):
    print("$ " + " ".join(command), flush=True)
    proc = subprocess.run(command, env=env, cwd=cwd, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    print(proc.stdout[-4000:], end="")
    if proc.returncode != 0:
        fail("%s exited with %d" % (command[0], proc.returncode))
    return proc.stdout


def clean_env(prefix):
    """The environment without the build tree: no PYTHONPATH, LD_LIBRARY_PATH, plugin paths."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "LD_LIBRARY_PATH", "PV_PLUGIN_PATH")}
    env["CMAKE_PREFIX_PATH"] = prefix
    return env


PYTHON_CHECK = r"""
import projectedtetra as pt
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkVolume, vtkVolumeProperty
import vtkmodules.vtkRenderingOpenGL2
assert pt.__file__.startswith(PREFIX), pt.__file__
mesh = pt.vtkPTBuiltInScene.NewMesh()
mapper = pt.vtkPTVolumeMapper()
mapper.SetInputData(mesh)
prop = vtkVolumeProperty()
pt.vtkPTBuiltInScene.ConfigureProperty(prop)
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
renderer = vtkRenderer()
renderer.AddVolume(volume)
pt.vtkPTBuiltInScene.ConfigureCamera(renderer.GetActiveCamera(), mesh.GetBounds())
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(64, 64)
window.AddRenderer(renderer)
window.Render()
assert mapper.GetNumberOfTetrahedra() == 71680, mapper.GetNumberOfTetrahedra()
assert mapper.GetNumberOfTrianglesDrawn() > 0
# The pure-Python modules beside the wrapped ones.
from projectedtetra import compare, images, scene
rgb = images.grab_rgb(window)
assert rgb.shape == (64, 64, 3), rgb.shape
assert compare.Difference(rgb, rgb).psnr == float("inf")
camera = renderer.GetActiveCamera()
assert scene.camera_to_dict(scene.camera_from_dict(scene.camera_to_dict(camera))) == \
    scene.camera_to_dict(camera)
tf = scene.tf_from_property(prop, [0, 0, 0])
assert scene.tf_from_property(scene.property_from_tf(tf), [0, 0, 0]) == tf
print("installed package", pt.__file__, "drew", mapper.GetNumberOfTrianglesDrawn(), "triangles")
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build-dir", required=True)
    parser.add_argument("--work-dir", required=True)
    parser.add_argument("--plugin", action="store_true", help="the plugin was built")
    parser.add_argument("--ptrender", action="store_true", help="ptrender was built")
    parser.add_argument("--python", default="/usr/bin/python3")
    args = parser.parse_args()

    work = os.path.abspath(args.work_dir)
    shutil.rmtree(work, ignore_errors=True)
    prefix = os.path.join(work, "prefix")
    run(["cmake", "--install", args.build_dir, "--prefix", prefix])

    expected = [
        "lib/cmake/projectedtetra/projectedtetra-config.cmake",
        "lib/cmake/projectedtetra/projectedtetra-config-version.cmake",
        "lib/cmake/projectedtetra/ProjectedTetrahedra-targets.cmake",
        "include/projectedtetra/vtkPTVolumeMapper.h",
        "include/projectedtetra/vtkPTTetrahedralize.h",
        "include/projectedtetra/ptRayIntegration.h",
        "include/projectedtetra/ptTransferFunction.h",
        "include/projectedtetra/ptFaceAdjacency.h",
        "lib/libvtkPTFilters.so",
        "lib/libvtkPTRendering.so",
        "lib/python3/site-packages/projectedtetra/__init__.py",
        "lib/python3/site-packages/projectedtetra/scene.py",
        "lib/python3/site-packages/projectedtetra/compare.py",
        "lib/python3/site-packages/projectedtetra/images.py",
        "lib/python3/site-packages/projectedtetra/vtkPTRendering.so",
        "lib/python3/site-packages/projectedtetra/vtkPTFilters.so",
    ]
    if args.ptrender:
        expected.append("bin/ptrender")
    if args.plugin:
        expected += ["lib/paraview-plugins/ProjectedTetrahedra/ProjectedTetrahedra.so",
                     "lib/paraview-plugins/ProjectedTetrahedra.plugins.xml"]
    missing = [f for f in expected if not os.path.exists(os.path.join(prefix, f))]
    if missing:
        fail("not installed: " + ", ".join(missing))
    # Nothing directly in include/: a generated header there (Python.h was
    # one) shadows the system's for anyone compiling against the prefix.
    stray = [f for f in os.listdir(os.path.join(prefix, "include"))
             if os.path.isfile(os.path.join(prefix, "include", f))]
    if stray:
        fail("headers directly in include/ (they shadow others): " + ", ".join(stray))
    print("install tree: %d expected files present, no stray headers" % len(expected))

    env = clean_env(prefix)
    downstream = os.path.join(work, "downstream")
    run(["cmake", "-S", os.path.join(HERE, "Downstream"), "-B", downstream, "-G", "Ninja",
         "-DCMAKE_BUILD_TYPE=Release"], env=env)
    run(["cmake", "--build", downstream], env=env)
    out = run([os.path.join(downstream, "ptdownstream")], env=env)
    if "71680 tetrahedra" not in out:
        fail("ptdownstream did not render the built-in scene")

    env_py = clean_env(prefix)
    env_py["PYTHONPATH"] = os.path.join(prefix, "lib/python3/site-packages")
    run([args.python, "-c", "PREFIX = %r\n" % prefix + PYTHON_CHECK], env=env_py)

    if args.plugin:
        # ParaView loads every plugin in PV_PLUGIN_PATH's folders at start.
        env_pv = clean_env(prefix)
        env_pv["PV_PLUGIN_PATH"] = os.path.join(prefix, "lib/paraview-plugins/ProjectedTetrahedra")
        out = run(["pvpython", "-c", "import paraview.simple as s\n"
                   "print('plugin proxies:', [n for n in dir(s) if 'ShirleyTuchman' in n])"],
                  env=env_pv)
        if "BinaryStarShirleyTuchman" not in out:
            fail("pvpython with PV_PLUGIN_PATH on the installed plugin did not load it")

    if args.ptrender:
        png = os.path.join(work, "ptrender.png")
        run([os.path.join(prefix, "bin/ptrender"), "--size", "64", "64", "--output", png],
            env=env)
        if not os.path.getsize(png):
            fail("the installed ptrender wrote an empty PNG")
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
