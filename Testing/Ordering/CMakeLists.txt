# Tests of the visibility orderings (vtkPTMPVOSort, ptFaceAdjacency.h,
# ptMPVOOrdering.h, and vtkPTCellCentroidSort for comparison): plain
# executables, no OpenGL. What an order gets wrong is measured by the
# brute-force checker pt::CountOrderViolations (ptOrderChecker.h), test
# code in a small library of its own that every ordering test links.
add_library(ptOrderChecker STATIC ptOrderChecker.cxx ptOrderChecker.h)
target_link_libraries(ptOrderChecker PUBLIC PT::Filters VTK::CommonCore)
target_include_directories(ptOrderChecker PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

set(pt_ordering_tests
  OrderingTestChecker OrderingTestConvex OrderingTestNonConvex OrderingTestCycles
  OrderingTestFaceAdjacency OrderingTestRealData OrderingTestBeginTraversal)
pt_add_cxx_test(NAME OrderingTestChecker SOURCES OrderingTestChecker.cxx LABELS ordering)
pt_add_cxx_test(NAME OrderingTestConvex SOURCES OrderingTestConvex.cxx
  LIBS VTK::FiltersCore VTK::CommonTransforms LABELS ordering)
pt_add_cxx_test(NAME OrderingTestNonConvex SOURCES OrderingTestNonConvex.cxx LABELS ordering)
pt_add_cxx_test(NAME OrderingTestCycles SOURCES OrderingTestCycles.cxx LABELS ordering)
pt_add_cxx_test(NAME OrderingTestFaceAdjacency SOURCES OrderingTestFaceAdjacency.cxx LABELS ordering)
pt_add_cxx_test(NAME OrderingTestBeginTraversal SOURCES OrderingTestBeginTraversal.cxx LABELS ordering)

# Real data from ../shared/data (PT_DATA_DIR); skips (125) when absent.
pt_add_cxx_test(NAME OrderingTestRealData SOURCES OrderingTestRealData.cxx
  LIBS VTK::IOLegacy ARGS "${PT_DATA_DIR}" LABELS "ordering;data")

# The sort benchmark: built, not run by ctest (speed is measured by
# benchmarks, never by timed tests). build/bin/tests/OrderingBenchmark.
if (PT_BUILD_BENCHMARK)
  pt_add_cxx_test(NAME OrderingBenchmark SOURCES OrderingBenchmark.cxx EXECUTABLE_ONLY)
  list(APPEND pt_ordering_tests OrderingBenchmark)
endif ()

foreach (test IN LISTS pt_ordering_tests)
  target_link_libraries(${test} PRIVATE ptOrderChecker)
endforeach ()
