# Regression images through VTK's testing harness (vtkRegressionTestImage).
# Baselines live in Testing/Baseline; a failing run leaves its image and the
# difference in the build's Testing/Temporary.
pt_add_cxx_test(NAME TestPTBuiltInScene SOURCES TestPTBuiltInScene.cxx EXECUTABLE_ONLY
  LIBS VTK::TestingRendering VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::FiltersSources)
foreach (mode IN ITEMS perspective parallel sphere)
  add_test(NAME RenderingPTBuiltInScene_${mode}
    COMMAND TestPTBuiltInScene ${mode}
      -V "${PT_BASELINE_DIR}/RenderingPTBuiltInScene_${mode}.png"
      -T "${PT_TEST_OUTPUT_DIR}")
  set_tests_properties(RenderingPTBuiltInScene_${mode} PROPERTIES LABELS "rendering")
endforeach ()

pt_add_cxx_test(NAME RenderingPTMapperInput SOURCES TestPTMapperInput.cxx LABELS rendering
  LIBS VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::FiltersGeneral VTK::ImagingCore)

# Progress and abort between the mapper's batches of cells.
pt_add_cxx_test(NAME RenderingPTMapperAbort SOURCES TestPTMapperAbort.cxx LABELS rendering
  LIBS VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::glew VTK::opengl)

# OpenGL out of memory for real (RLIMIT_AS), an error and no frame composited;
# the next frame right. Not under AddressSanitizer (it skips).
pt_add_cxx_test(NAME RenderingPTMapperGLErrors SOURCES TestPTMapperGLErrors.cxx LABELS rendering
  LIBS VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::glew VTK::opengl)
