# The Python package `projectedtetra` from the build tree, in a plain VTK
# pipeline (vtkPTBinaryStarSource -> vtkPTTetrahedralize -> vtkPTVolumeMapper),
# run by the system Python and, when present, by ParaView's pvpython. Both
# compare against the one baseline Testing/Baseline/PythonPTVolume.png.
set(pt_python_args
  "${CMAKE_CURRENT_SOURCE_DIR}/TestPTVolume.py"
  --baseline "${PT_BASELINE_DIR}/PythonPTVolume.png"
  --output-dir "${PT_TEST_OUTPUT_DIR}")

add_test(NAME PythonPTVolume COMMAND "${Python3_EXECUTABLE}" ${pt_python_args} --name PythonPTVolume)
set(pt_python_tests PythonPTVolume)

find_program(PVPYTHON_EXECUTABLE NAMES pvpython DOC "ParaView's Python interpreter")
if (PVPYTHON_EXECUTABLE)
  # --force-offscreen-rendering: pvpython must not open a window of its own.
  add_test(NAME PythonPTVolume_pvpython
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering ${pt_python_args}
      --name PythonPTVolume_pvpython)
  list(APPEND pt_python_tests PythonPTVolume_pvpython)
else ()
  message(STATUS "pvpython not found: PythonPTVolume_pvpython is not added")
endif ()

set_tests_properties(${pt_python_tests} PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}"
  SKIP_RETURN_CODE 125
  LABELS "python"
  TIMEOUT 300)

# Orderings rendered: MPVO, centroid and automatic against the A-buffer on
# non-convex meshes (built and from PT_DATA_DIR) and a visibility cycle.
add_test(NAME PythonPTOrderings
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTOrderings.py" --data "${PT_DATA_DIR}")
set_tests_properties(PythonPTOrderings PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}" LABELS "python;ordering" TIMEOUT 600)

# Non-finite values (NaN, infinities) in scalars and coordinates: the cells
# they touch dropped, counted, said once, by both methods and ptrender.
add_test(NAME PythonPTNonFinite
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTNonFinite.py"
    $<$<BOOL:${PT_BUILD_PTRENDER}>:--ptrender> $<$<BOOL:${PT_BUILD_PTRENDER}>:$<TARGET_FILE:ptrender>>)
set_tests_properties(PythonPTNonFinite PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}" LABELS "python;rendering" TIMEOUT 300)

# Any vtkDataSet as input (image data through SetInputData and the
# pipeline), SetInputData(None), and polygonal data refused clearly.
add_test(NAME PythonPTInputTypes
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTInputTypes.py")
set_tests_properties(PythonPTInputTypes PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}" LABELS "python;rendering" TIMEOUT 300)

# One mapper in two render windows: no GL errors, the same images.
add_test(NAME PythonPTSharedMapper
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTSharedMapper.py")
set_tests_properties(PythonPTSharedMapper PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}" LABELS "python;rendering" TIMEOUT 300)

# The exact method on large meshes (TestPTLargeMeshes.py): cell ids past
# 2^23 (8.46 million tetrahedra, the built-in scene's with the highest ids,
# against the reference; about 20 s, 5.3 GB), and a mesh past one texture
# buffer's limit (22.4 million, the built-in scene's cells in the second
# buffer, against the reference; about 95 s, 9.6 GB).
add_test(NAME PythonPTLargeCellIds
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTLargeMeshes.py")
add_test(NAME PythonPTBeyondTextureLimit
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTLargeMeshes.py"
    --beyond-texture-limit)
set_tests_properties(PythonPTLargeCellIds PythonPTBeyondTextureLimit PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}" LABELS "python;large" TIMEOUT 600)

# Automatic ordering's verified MPVO order (TestPTVerifiedOrder.py): on
# constructed meshes where MPVONC is wrong the check finds violations and the
# A-buffer draws; automatic equals the A-buffer within 1/255 there and on the
# non-convex meshes of PT_DATA_DIR (skipped when absent), both methods.
add_test(NAME PythonPTVerifiedOrder
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTVerifiedOrder.py" --data "${PT_DATA_DIR}")
set_tests_properties(PythonPTVerifiedOrder PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}" LABELS "python;ordering;rendering" TIMEOUT 900)

# Interactive frames (TestPTInteractive.py): a tiny allocated render time
# raises the image sample distance (a reduced image, the still one on a
# coarser grid, 1/16 of the pixels), the next still frame is the normal
# image exactly, and opaque geometry still hides the volume at the reduced
# resolution; both methods, an offset viewport, a multisampled window.
add_test(NAME PythonPTInteractive
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTInteractive.py")
set_tests_properties(PythonPTInteractive PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}" LABELS "python;rendering" TIMEOUT 300)

# The mapper's grid bars (SetGridBars, issue #14 item 4): off unchanged bit
# for bit, the bars equal to vtkPTGridBarsSource drawn as an actor (under the
# volume's matrix), no volume in front of a bar nearer than the mesh; both
# methods and maximum intensity (the exact cut against the reference:
# Accuracy_grid_bars).
add_test(NAME PythonPTGridBars
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTGridBars.py"
    --output-dir "${PT_TEST_OUTPUT_DIR}/GridBars")
set_tests_properties(PythonPTGridBars PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}" LABELS "python;rendering" TIMEOUT 300)

# The grid-bars example (Examples/Python/grid_bars.py) runs and writes its
# PNG (the built-in scene, offscreen).
add_test(NAME PythonPTGridBarsExample
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/grid_bars.py"
    --size 160 120 --output "${PT_TEST_OUTPUT_DIR}/grid-bars-example.png")
set_tests_properties(PythonPTGridBarsExample PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}" LABELS "python" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "wrote .*grid-bars-example.png: 71680 tetrahedra, 2 grid bar planes per axis")

# Frames whose image cannot change (ReuseUnchangedImages, issue #11 item 3):
# nothing changed composites the last float image again, the window bit for
# bit a mapper's with reuse off; each change the image depends on (camera,
# transfer function, property, matrix, scalars in place, mapper setting,
# lights, size, an opaque actor, CaptureVolumeImage) draws it again.
add_test(NAME PythonPTReuse
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTReuse.py")
set_tests_properties(PythonPTReuse PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}" LABELS "python;rendering" TIMEOUT 300)

# Early ray termination (TestPTEarlyRayTermination.py): the exact method
# drawn front to back skips the fragments of saturated pixels on a dense
# binary star, the image within 2^-14 of the one drawn back to front and
# within 1/255 of the reference; classic and the A-buffer draw as before.
add_test(NAME PythonPTEarlyRayTermination
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTEarlyRayTermination.py")
set_tests_properties(PythonPTEarlyRayTermination PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}" LABELS "python;rendering" TIMEOUT 300)
