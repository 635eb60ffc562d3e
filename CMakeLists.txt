# Projected Tetrahedra (Shirley & Tuchman 1990) for VTK and ParaView.
#
# One toolchain: Debian's ParaView 5.11 and the VTK 9.2 inside it. The two VTK
# modules (Filters, Rendering) are built once, wrapped for Python, and the
# ParaView plugin (Plugin/, XML/) wraps the same modules for client-server.
cmake_minimum_required(VERSION 3.16)
project(ProjectedTetrahedra VERSION 0.1.0 LANGUAGES C CXX)

# What to build (README.md, "Building by hand"). The VTK modules and their
# Python package are always built; the rest can be left out.
option(PT_BUILD_PLUGIN "Build the ParaView plugin (Plugin/, XML/)" ON)
option(PT_BUILD_PTRENDER "Build the command-line renderer ptrender" ON)
include(CTest) # BUILD_TESTING (default ON): the tests under Testing/
include(CMakeDependentOption)
cmake_dependent_option(PT_BUILD_BENCHMARK
  "Build the benchmarks (Testing/Benchmark, OrderingBenchmark) with the tests" ON
  "BUILD_TESTING" OFF)

# Sanitizers for the project's own code (README.md, "Limits and bad input"):
# e.g. -DPT_SANITIZE=address,undefined. The test SanitizedBuild builds a tree
# this way and runs the unit, filter, reference and command-line tests in it.
set(PT_SANITIZE "" CACHE STRING
  "Comma-separated -fsanitize= list for the project's code (empty: none)")
if (PT_SANITIZE)
  add_compile_options("-fsanitize=${PT_SANITIZE}" -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options("-fsanitize=${PT_SANITIZE}")
endif ()

# The fuzz target of the parsers (Testing/Fuzz, README.md "Limits and bad
# input"): -DPT_FUZZ=ON with clang builds `ptfuzz` (libFuzzer) and
# instruments the project's code for it. The test FuzzReaders builds such a
# tree and runs it on the seed corpus.
option(PT_FUZZ "Build the libFuzzer target ptfuzz (clang only)" OFF)
if (PT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif ()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(BUILD_SHARED_LIBS ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# Python first, pinned to the system interpreter that sees ParaView's
# vtkmodules (the pyenv python on PATH does not).
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter")
endif ()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
# RemotingViews only: a plain find_package(ParaView) asks for Qt5 dev packages.
find_package(ParaView REQUIRED COMPONENTS RemotingViews)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(PT_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/projectedtetra")

# --- VTK modules ------------------------------------------------------------
vtk_module_find_modules(pt_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering")
vtk_module_scan(
  MODULE_FILES     ${pt_module_files}
  REQUEST_MODULES  PT::Filters PT::Rendering
  PROVIDES_MODULES pt_modules
  WANT_BY_DEFAULT  ON
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES              ${pt_modules}
  INSTALL_EXPORT       ProjectedTetrahedra
  ARCHIVE_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION  "${CMAKE_INSTALL_INCLUDEDIR}/projectedtetra"
  CMAKE_DESTINATION    "${PT_CMAKE_DESTINATION}"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/ProjectedTetrahedra"
  ENABLE_WRAPPING      ON)

# --- Python package `projectedtetra` ----------------------------------------
# lib/python3/site-packages in the build tree and under the install prefix;
# README says which PYTHONPATH makes it importable from /usr/bin/python3 and
# pvpython. No TARGET: that is for static builds, and its generated header
# would be installed as include/<target name>.h (it was include/Python.h,
# shadowing CPython's).
set(PT_PYTHON_SITE "lib/python3/site-packages")
vtk_module_wrap_python(
  MODULES             ${pt_modules}
  PYTHON_PACKAGE      projectedtetra
  MODULE_DESTINATION  "${PT_PYTHON_SITE}"
  CMAKE_DESTINATION   "${PT_CMAKE_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_EXPORT      ProjectedTetrahedraPython
  BUILD_STATIC        OFF)
# The package's own Python: __init__.py (it imports the wrapped classes) and
# the pure-Python modules, copied beside the wrapped ones (configure_file: an
# edit is copied again at the next build) and installed with them.
set(pt_python_sources __init__.py scene.py compare.py images.py)
foreach (pt_python_source IN LISTS pt_python_sources)
  configure_file("Rendering/Python/projectedtetra/${pt_python_source}"
    "${CMAKE_BINARY_DIR}/${PT_PYTHON_SITE}/projectedtetra/${pt_python_source}" COPYONLY)
  install(FILES "${CMAKE_BINARY_DIR}/${PT_PYTHON_SITE}/projectedtetra/${pt_python_source}"
    DESTINATION "${PT_PYTHON_SITE}/projectedtetra")
endforeach ()

# --- CMake package: find_package(projectedtetra) -----------------------------
# Gives the imported targets PT::Filters and PT::Rendering (CMake/README.md).
include(CMakePackageConfigHelpers)
configure_package_config_file(CMake/projectedtetra-config.cmake.in
  "${CMAKE_BINARY_DIR}/CMakeFiles/projectedtetra-config.cmake"
  INSTALL_DESTINATION "${PT_CMAKE_DESTINATION}"
  PATH_VARS CMAKE_INSTALL_BINDIR PT_PYTHON_SITE)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/CMakeFiles/projectedtetra-config-version.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/CMakeFiles/projectedtetra-config.cmake"
  "${CMAKE_BINARY_DIR}/CMakeFiles/projectedtetra-config-version.cmake"
  DESTINATION "${PT_CMAKE_DESTINATION}")

# --- ParaView plugin --------------------------------------------------------
# lib/paraview-plugins/ProjectedTetrahedra/ProjectedTetrahedra.so, and
# lib/paraview-plugins/ProjectedTetrahedra.plugins.xml, which lists it for
# ParaView's plugin manager without autoloading it (README.md: loading and
# autoloading).
if (PT_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  pt_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS              ${pt_plugins}
    RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-plugins"
    PLUGINS_FILE_NAME    "ProjectedTetrahedra.plugins.xml"
    HEADERS_DESTINATION  "${CMAKE_INSTALL_INCLUDEDIR}/projectedtetra"
    TARGET               PT::paraview_plugins)
endif ()

# --- Command-line renderer and tests ------------------------------------------
if (PT_BUILD_PTRENDER)
  add_subdirectory(Rendering/ptrender)
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
