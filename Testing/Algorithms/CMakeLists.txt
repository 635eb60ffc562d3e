# Unit tests of the paper's steps as plain code: no OpenGL, no render window.
foreach (test IN ITEMS TestCoveringPolygon TestPixelCentres TestTetraClassification TestThickPoint TestRayIntegration TestShading TestPointGradients TestTransferFunction TestMarchingTetrahedron)
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${test}.cxx")
    pt_add_cxx_test(NAME ${test} SOURCES ${test}.cxx LABELS unit)
  endif ()
endforeach ()
