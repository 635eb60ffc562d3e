# The ParaView plugin under pvbatch (ParaViewPTVolume.py says what each run
# checks). Rendering needs a display: ctest runs under Xvfb (.ci/test).
#  ParaViewPTVolume        Wavelet 20^3 -> Tetrahedralize shown as Volume:
#                          the mode list gets "Projected Tetrahedra
#                          (Shirley-Tuchman)", the mapper's properties are
#                          exposed and reach it, the image matches
#                          Baseline/ParaViewPTVolume.png, VTK's modes still
#                          work, structured grids get the mode too.
#  ParaViewPTBinaryStar    the paper's scene through the plugin's source and
#                          filter proxies, with vtkPTBuiltInScene's transfer
#                          function and camera: ParaView must give the image
#                          of the VTK-level test (its baseline
#                          RenderingPTBuiltInScene_perspective.png).
#  ...MPI                  the same on 2 ranks (IceT ordered compositing).
#                          Each rank's piece is composited in 8 bits, so
#                          faint regions differ by a few values from the
#                          serial image: a looser mean bound.
if (TARGET ParaView::pvbatch)
  set(pt_pvbatch "$<TARGET_FILE:ParaView::pvbatch>")
else ()
  find_program(PVBATCH_EXECUTABLE pvbatch
    HINTS "${ParaView_PREFIX_PATH}/bin"
    DOC "ParaView's pvbatch, for the plugin tests")
  if (NOT PVBATCH_EXECUTABLE)
    message(STATUS "pvbatch not found: ParaView plugin tests not added")
    return ()
  endif ()
  set(pt_pvbatch "${PVBATCH_EXECUTABLE}")
endif ()

find_program(PT_MPIEXEC NAMES mpiexec mpirun DOC "MPI launcher, for the parallel pvbatch tests")
set(pt_mpi_flags)
if (PT_MPIEXEC)
  execute_process(COMMAND "${PT_MPIEXEC}" --version
    OUTPUT_VARIABLE pt_mpi_version ERROR_VARIABLE pt_mpi_version RESULT_VARIABLE pt_mpi_rc)
  if (pt_mpi_version MATCHES "Open MPI|OpenRTE")
    # Open MPI refuses root (containers, CI) and more ranks than cores by default.
    set(pt_mpi_flags --allow-run-as-root --oversubscribe)
  endif ()
else ()
  message(STATUS "mpiexec not found: parallel ParaView plugin tests not added")
endif ()

# pt_add_pvbatch_test(<name> <baseline> [MPI] [ARGS <script args>...])
function (pt_add_pvbatch_test name baseline)
  cmake_parse_arguments(arg "MPI" "" "ARGS" ${ARGN})
  set(command
    "${pt_pvbatch}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPTVolume.py"
      --plugin "$<TARGET_FILE:ProjectedTetrahedra>"
      -V "${PT_BASELINE_DIR}/${baseline}"
      -T "${PT_TEST_OUTPUT_DIR}"
      --name "${name}"
      ${arg_ARGS})
  set(labels "paraview;rendering")
  if (arg_MPI)
    if (NOT PT_MPIEXEC)
      return ()
    endif ()
    set(command "${PT_MPIEXEC}" ${pt_mpi_flags} -n 2 ${command} --parallel 2 --max-mean-difference 2.5)
    list(APPEND labels "mpi")
  endif ()
  add_test(NAME "${name}" COMMAND ${command})
  set_tests_properties("${name}" PROPERTIES
    LABELS "${labels}"
    # The build tree's Python package: the mapper's counters, vtkPTBuiltInScene.
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PT_PYTHON_SITE}"
    # A VTK error or warning printed by any rank fails the test.
    FAIL_REGULAR_EXPRESSION "ERR\\|;WARN\\|;Traceback"
    TIMEOUT 300)
endfunction ()

pt_add_pvbatch_test(ParaViewPTVolume ParaViewPTVolume.png)
pt_add_pvbatch_test(ParaViewPTVolumeMPI ParaViewPTVolume.png MPI)
pt_add_pvbatch_test(ParaViewPTBinaryStar RenderingPTBuiltInScene_perspective.png
  ARGS --scene binarystar)
pt_add_pvbatch_test(ParaViewPTBinaryStarMPI RenderingPTBuiltInScene_perspective.png MPI
  ARGS --scene binarystar)

# ParaViewPTCellData, ParaViewPTPanel: ParaViewPTPanel.py says what each
# checks (a cell array coloured and drawn with no error; the panel's
# groups, visibility hints, entries and read-only properties).
foreach (pt_part IN ITEMS CellData Panel)
  string(TOLOWER "${pt_part}" pt_part_arg)
  add_test(NAME "ParaViewPT${pt_part}"
    COMMAND "${pt_pvbatch}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPTPanel.py"
      --plugin "$<TARGET_FILE:ProjectedTetrahedra>"
      -T "${PT_TEST_OUTPUT_DIR}"
      --part "${pt_part_arg}")
  set_tests_properties("ParaViewPT${pt_part}" PROPERTIES
    LABELS "paraview;rendering"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PT_PYTHON_SITE}"
    FAIL_REGULAR_EXPRESSION "ERR\\|;WARN\\|;Traceback"
    TIMEOUT 300)
endforeach ()

# ParaViewPTVectorColoring: colouring by a vector array renders what the
# colour menu picks (Magnitude, a component), as for the same values given
# as a scalar array.
add_test(NAME ParaViewPTVectorColoring
  COMMAND "${pt_pvbatch}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPTVectorColoring.py"
    --plugin "$<TARGET_FILE:ProjectedTetrahedra>"
    -T "${PT_TEST_OUTPUT_DIR}")
set_tests_properties(ParaViewPTVectorColoring PROPERTIES
  LABELS "paraview;rendering"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PT_PYTHON_SITE}"
  FAIL_REGULAR_EXPRESSION "ERR\\|;WARN\\|;Traceback"
  TIMEOUT 300)

# ParaViewPTBlendMode: the representation's Blend Mode (Maximum, Minimum,
# Average Intensity) reaches the mapper, and both methods render what the
# reference renderer does, within 1/255 in float, with no sort.
add_test(NAME ParaViewPTBlendMode
  COMMAND "${pt_pvbatch}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPTBlendMode.py"
    --plugin "$<TARGET_FILE:ProjectedTetrahedra>"
    -T "${PT_TEST_OUTPUT_DIR}")
set_tests_properties(ParaViewPTBlendMode PROPERTIES
  LABELS "paraview;rendering"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PT_PYTHON_SITE}"
  FAIL_REGULAR_EXPRESSION "ERR\\|;WARN\\|;Traceback"
  TIMEOUT 300)

# ParaViewPTShade: the plugin's Shade (and its coefficients) reaches the
# mapper, changes the image, and gives what the Python API (a
# vtkVolumeProperty with Shade on) gives with the view's lights, both
# methods, and the exact method the reference's image, within 1/255.
add_test(NAME ParaViewPTShade
  COMMAND "${pt_pvbatch}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPTShade.py"
    --plugin "$<TARGET_FILE:ProjectedTetrahedra>"
    -T "${PT_TEST_OUTPUT_DIR}")
set_tests_properties(ParaViewPTShade PROPERTIES
  LABELS "paraview;rendering"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PT_PYTHON_SITE}"
  FAIL_REGULAR_EXPRESSION "ERR\\|;WARN\\|;Traceback"
  TIMEOUT 300)

# ParaViewPTIsosurfaces: the plugin's Isosurfaces, Isosurface Values and
# Isosurface Opacity reach the mapper, change the image, and give what the
# Python API (the vtkVolumeProperty's isovalues) gives, both methods, and the
# exact method the reference's image, within 1/255.
add_test(NAME ParaViewPTIsosurfaces
  COMMAND "${pt_pvbatch}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPTIsosurfaces.py"
    --plugin "$<TARGET_FILE:ProjectedTetrahedra>"
    -T "${PT_TEST_OUTPUT_DIR}")
set_tests_properties(ParaViewPTIsosurfaces PROPERTIES
  LABELS "paraview;rendering"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PT_PYTHON_SITE}"
  FAIL_REGULAR_EXPRESSION "ERR\\|;WARN\\|;Traceback"
  TIMEOUT 300)

# ParaViewPTClientServer: a pvserver started by the test on a free localhost
# port and a pvpython client, for the plugin loaded on both sides (renders
# with our mode), on the server only and on the client only (no crash, the
# messages ParaView gives). Error lines are expected in the one-side cases,
# so the script itself judges each side's output.
find_program(PT_PVSERVER pvserver HINTS "${ParaView_PREFIX_PATH}/bin" DOC "ParaView's pvserver")
find_program(PT_PVPYTHON pvpython HINTS "${ParaView_PREFIX_PATH}/bin" DOC "ParaView's pvpython")
if (PT_PVSERVER AND PT_PVPYTHON)
  add_test(NAME ParaViewPTClientServer
    COMMAND "${PT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPTClientServer.py"
      --plugin "$<TARGET_FILE:ProjectedTetrahedra>"
      --pvserver "${PT_PVSERVER}" --pvpython "${PT_PVPYTHON}"
      -T "${PT_TEST_OUTPUT_DIR}")
  set_tests_properties(ParaViewPTClientServer PROPERTIES
    LABELS "paraview;rendering;clientserver"
    FAIL_REGULAR_EXPRESSION "Traceback"
    TIMEOUT 600)
else ()
  message(STATUS "pvserver or pvpython not found: ParaViewPTClientServer not added")
endif ()

# ParaViewPTInteractive: ParaView's interactive renders (InteractiveRender)
# reach the mapper as interactive frames, still renders at distance 1 and
# unchanged, the LOD threshold decides whether the mapper is called while
# rotating, the interaction properties reach the mapper (no timings).
add_test(NAME ParaViewPTInteractive
  COMMAND "${pt_pvbatch}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPTInteractive.py"
    --plugin "$<TARGET_FILE:ProjectedTetrahedra>"
    -T "${PT_TEST_OUTPUT_DIR}")
set_tests_properties(ParaViewPTInteractive PROPERTIES
  LABELS "paraview;rendering"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PT_PYTHON_SITE}"
  FAIL_REGULAR_EXPRESSION "ERR\\|;WARN\\|;Traceback"
  TIMEOUT 300)

# ParaViewPTHelp: the plugin's help pages (PT_PLUGIN_HELP, Plugin/CMakeLists.txt):
# the overview and a page per proxy, every panel property with its
# documentation, embedded in the plugin.
if (PT_PLUGIN_HELP)
  add_test(NAME ParaViewPTHelp
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginHelp.py"
      --qch "${PROJECT_BINARY_DIR}/Plugin/paraview_help/ProjectedTetrahedra.qch"
      --plugin "$<TARGET_FILE:ProjectedTetrahedra>"
      --xml "${PROJECT_SOURCE_DIR}/XML/ProjectedTetrahedra.xml")
  set_tests_properties(ParaViewPTHelp PROPERTIES LABELS "paraview" TIMEOUT 60)
endif ()

# ParaViewPTParallel: parallel images equal to serial. A pvpython driver runs
# pvbatch on 1 rank and under mpiexec on 2 and 3, on SPX (non-convex) from
# ../shared/data redistributed by ParaView's RedistributeDataSet (Split
# cells) with Use Data Partitions, and compares the images (exact: within
# 2/255 at 2 ranks, 4/255 at 3, IceT's 8-bit compositing; classic: no
# further from the exact image than in serial); a .pvtu with one ghost
# level draws each cell once. Skips (125) without the data.
if (PT_PVPYTHON AND PT_MPIEXEC)
  set(pt_parallel_flags)
  foreach (pt_flag IN LISTS pt_mpi_flags)
    list(APPEND pt_parallel_flags "--mpi-flag=${pt_flag}")
  endforeach ()
  add_test(NAME ParaViewPTParallel
    COMMAND "${PT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPTParallel.py"
      --plugin "$<TARGET_FILE:ProjectedTetrahedra>"
      --pvbatch "${pt_pvbatch}" --mpiexec "${PT_MPIEXEC}" ${pt_parallel_flags}
      --data "${PT_DATA_DIR}"
      -T "${PT_TEST_OUTPUT_DIR}/ParaViewPTParallel")
  set_tests_properties(ParaViewPTParallel PROPERTIES
    LABELS "paraview;rendering;mpi;parallel"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PT_PYTHON_SITE}"
    FAIL_REGULAR_EXPRESSION "Traceback"
    SKIP_RETURN_CODE 125
    TIMEOUT 900)
endif ()
