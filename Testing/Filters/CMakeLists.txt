# Tests of the Filters module (vtkPTTetrahedralize, vtkPTBinaryStarSource,
# ptCheckerboard.h, ptTetrahedralMesh.h): plain executables, no OpenGL.
foreach (test IN ITEMS FiltersTestCheckerboard FiltersTestStructured FiltersTestBinaryStar
    FiltersTestTetrahedralMesh FiltersTestGridBars)
  pt_add_cxx_test(NAME ${test} SOURCES ${test}.cxx LABELS filters)
endforeach ()

pt_add_cxx_test(NAME FiltersTestProgress SOURCES FiltersTestProgress.cxx
  LIBS VTK::CommonSystem LABELS filters)

pt_add_cxx_test(NAME FiltersTestUnstructured SOURCES FiltersTestUnstructured.cxx
  LIBS VTK::FiltersVerdict LABELS filters)

# Real data from ../shared/data (PT_DATA_DIR); skips (125) when absent.
pt_add_cxx_test(NAME FiltersTestRealData SOURCES FiltersTestRealData.cxx
  LIBS VTK::FiltersVerdict VTK::IOLegacy VTK::IOXML VTK::CommonSystem
  ARGS "${PT_DATA_DIR}" LABELS "filters;data")
