# Accuracy where projected tetrahedra fail: every scene rendered by the
# mapper's exact and classic methods and by VTK's vtkProjectedTetrahedraMapper,
# against the exact CPU reference (vtkPTReferenceRenderer), with RMSE, PSNR and
# the largest error on the 8-bit images (README.md, "the exact image"). The exact method is
# asserted (PSNR >= 50 dB, largest error < 2/255); the others are printed.
# Images for inspection in Testing/Temporary/Accuracy/<scene>/. Scenes on
# ../shared/data (or $PT_DATA_DIR) skip (status 125) when the file is absent.
foreach (scene IN ITEMS
    builtin           # the built-in scene (vtkPTBuiltInScene)
    builtin_dense     # the same, unit distance / 10: ten times the extinction
    builtin_diverging # the same, colours in the Diverging colour space (ParaView's default)
    builtin_offset    # the same, scalars and transfer function mapped to 1e4 + 1e-3 s
    builtin_huge      # the same mapped to 1e300 s (beyond single precision's range)
    builtin_tiny      # the same mapped to 1e-300 s
    builtin_opaque_unit # unit distance 1e-300: every visible opacity opaque at once
    builtin_opacity_one # a transfer function reaching opacity 1 (infinite extinction, clamped)
    builtin_inside    # the camera inside the mesh
    builtin_wide      # 60-degree perspective close up
    builtin_far       # the built-in view from a million times farther, zoomed to fit
    builtin_clipped   # both clipping planes through the mesh
    builtin_wide_clipping # clipping range [1e-300, 1e300]
    boundary_layer    # a layer of cells 1/1000 of the domain thick, the scalar varying across it
    opaque_sphere     # an opaque vtkSphereSource actor inside the built-in scene
    bluntfin          # PT_DATA_DIR/bluntfin_tets_merged.vtu, Density
    comb              # PT_DATA_DIR/comb_tets_merged.vtu, Density
    spx               # PT_DATA_DIR/spx.vtk, scalars
    fertility         # PT_DATA_DIR/fertility_ftetwild.vtu, heat
    grid_bars         # the built-in scene with the mapper's grid bars (the reference: the same bars as opaque geometry)
    fertility_grid_bars) # fertility with grid bars through its volume
  add_test(NAME Accuracy_${scene}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestAccuracy.py"
      --output-dir "${PT_TEST_OUTPUT_DIR}/Accuracy"
      --data-dir "${PT_DATA_DIR}"
      ${scene})
  set_tests_properties(Accuracy_${scene} PROPERTIES
    ENVIRONMENT "${PT_PYTHON_TEST_ENV}"
    SKIP_RETURN_CODE 125
    LABELS "accuracy"
    TIMEOUT 600)
endforeach ()

# The intensity blend modes (maximum, minimum, average intensity projection)
# against the reference, both methods, within 1/255 in float everywhere
# (TestBlendModes.py): the built-in scene, its opacity mirrored (the minimum
# seen; the maximum of transparent cells decides a pixel), a restricted
# AverageIPScalarRange, NaN scalars, an opaque sphere cutting the segments,
# and two real meshes (non-convex spx, fertility; skip, status 125, when the
# file is absent).
foreach (case IN ITEMS
    builtin:maximum builtin:average builtin_inverted:minimum builtin_inverted:maximum
    builtin_average_range:average builtin_nan:maximum builtin_nan:average
    opaque_sphere:maximum opaque_sphere:average
    spx:maximum spx:minimum spx:average fertility:maximum)
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 scene)
  list(GET parts 1 mode)
  add_test(NAME Accuracy_blend_${scene}_${mode}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBlendModes.py"
      --output-dir "${PT_TEST_OUTPUT_DIR}/Accuracy"
      --data-dir "${PT_DATA_DIR}"
      ${scene} ${mode})
  set_tests_properties(Accuracy_blend_${scene}_${mode} PROPERTIES
    ENVIRONMENT "${PT_PYTHON_TEST_ENV}"
    SKIP_RETURN_CODE 125
    LABELS "accuracy"
    TIMEOUT 600)
endforeach ()

# Shading (the volume property's Shade, VTK's GPU ray cast lighting from
# each cell's gradient) against the reference, both methods (TestShading.py):
# exact within 1/255 in float everywhere, classic printed; every pixel
# finite, also with flat and nearly flat cells (builtin_degenerate). Lights:
# one headlight (VTK's default lighting), one scene light, a scene and a
# camera light, ParaView's light kit.
foreach (case IN ITEMS
    builtin:headlight builtin:one builtin:two builtin:lightkit
    builtin_parallel:headlight builtin_parallel:two builtin_inside:one
    builtin_degenerate:headlight builtin_degenerate:two opaque_sphere:one
    spx:two fertility:headlight fertility:two)
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 scene)
  list(GET parts 1 lights)
  add_test(NAME Accuracy_shading_${scene}_${lights}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestShading.py"
      --output-dir "${PT_TEST_OUTPUT_DIR}/Accuracy"
      --data-dir "${PT_DATA_DIR}"
      ${scene} ${lights})
  set_tests_properties(Accuracy_shading_${scene}_${lights} PROPERTIES
    ENVIRONMENT "${PT_PYTHON_TEST_ENV}"
    SKIP_RETURN_CODE 125
    LABELS "accuracy"
    TIMEOUT 600)
endforeach ()

# The smoothed gradient (SetShadeGradient(SMOOTHED_GRADIENT),
# ptPointGradients.h) the same way: exact within 1/255 of the reference lit
# the same way, every pixel finite (also with degenerate cells), the
# smoothed reference different from the cell-gradient one.
foreach (case IN ITEMS
    builtin:one builtin:headlight builtin_degenerate:two fertility:two)
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 scene)
  list(GET parts 1 lights)
  add_test(NAME Accuracy_shading_smoothed_${scene}_${lights}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestShading.py"
      --output-dir "${PT_TEST_OUTPUT_DIR}/Accuracy"
      --data-dir "${PT_DATA_DIR}"
      --gradient smoothed ${scene} ${lights})
  set_tests_properties(Accuracy_shading_smoothed_${scene}_${lights} PROPERTIES
    ENVIRONMENT "${PT_PYTHON_TEST_ENV}"
    SKIP_RETURN_CODE 125
    LABELS "accuracy"
    TIMEOUT 600)
endforeach ()

# Embedded isosurfaces (the property's isovalues, an opacity and colour each)
# against the reference, both methods (TestIsosurfaces.py): exact within 1/255
# in float everywhere, classic (marching tetrahedra) printed; one surface,
# three nested, an opaque one, the default style, shaded; values out of the
# range (nothing drawn, no error), NaN (one error), degenerate cells (every
# pixel finite).
foreach (case IN ITEMS
    builtin:one builtin:nested builtin:opaque builtin:default builtin:shaded
    builtin:out_of_range builtin:nan builtin_parallel:nested builtin_inside:nested
    builtin_degenerate:nested opaque_sphere:nested
    fertility:one fertility:nested fertility:opaque spx:nested layers:faces layers:opaque)
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 scene)
  list(GET parts 1 kind)
  add_test(NAME Accuracy_isosurfaces_${scene}_${kind}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestIsosurfaces.py"
      --output-dir "${PT_TEST_OUTPUT_DIR}/Accuracy"
      --data-dir "${PT_DATA_DIR}"
      ${scene} ${kind})
  set_tests_properties(Accuracy_isosurfaces_${scene}_${kind} PROPERTIES
    ENVIRONMENT "${PT_PYTHON_TEST_ENV}"
    SKIP_RETURN_CODE 125
    LABELS "accuracy"
    TIMEOUT 600)
endforeach ()

# Opaque isosurfaces are the classic isosurface rendering: two nested ones in a
# transparent volume, both methods, against vtkContourFilter's polygons drawn
# by VTK, every pixel's surface within one pixel (TestOpaqueIsosurfaces.py).
foreach (scene IN ITEMS builtin fertility)
  add_test(NAME Accuracy_opaque_isosurfaces_${scene}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestOpaqueIsosurfaces.py"
      --output-dir "${PT_TEST_OUTPUT_DIR}/Accuracy"
      --data-dir "${PT_DATA_DIR}"
      ${scene})
  set_tests_properties(Accuracy_opaque_isosurfaces_${scene} PROPERTIES
    ENVIRONMENT "${PT_PYTHON_TEST_ENV}"
    SKIP_RETURN_CODE 125
    LABELS "accuracy"
    TIMEOUT 600)
endforeach ()

# ptrender --method reference: the same scene through the reference, its
# --raw (A = 1 - T) and PNG, --frames, and agreement with the exact method
# (raw_float: the two --raw in float).
if (NOT PT_BUILD_PTRENDER)
  return ()
endif ()
foreach (case IN ITEMS builtin raw_float scene_files frames background_grid cell_scalars components
    errors blend shade isosurface)
  add_test(NAME Accuracy_ptrender_reference_${case}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTRenderReference.py"
      --ptrender "$<TARGET_FILE:ptrender>"
      --output-dir "${PT_TEST_OUTPUT_DIR}/Accuracy/ptrender"
      ${case})
  set_tests_properties(Accuracy_ptrender_reference_${case} PROPERTIES
    ENVIRONMENT "${PT_PYTHON_TEST_ENV}"
    LABELS "accuracy;cli"
    TIMEOUT 300)
endforeach ()
