# Tests, run by ctest under Xvfb (README's test command). Each area has its
# own folder; data from ../shared/data (or $PT_DATA_DIR) is used from there
# and tests that need it skip with a clear message when it is absent.
set(PT_TESTING_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(PT_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Baseline")
set(PT_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${PT_TEST_OUTPUT_DIR}")
if (DEFINED ENV{PT_DATA_DIR})
  set(PT_DATA_DIR "$ENV{PT_DATA_DIR}")
else ()
  get_filename_component(PT_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
endif ()
# The environment of the Python tests: the build tree's package
# `projectedtetra` (its wrapped classes and its modules scene, compare, images).
set(PT_PYTHON_TEST_ENV
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${PT_PYTHON_SITE}"
  "LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")

# pt_add_cxx_test(NAME <name> SOURCES <files> [LIBS <targets>] [ARGS <args>] [LABELS ..]
#                 [EXECUTABLE_ONLY])
# EXECUTABLE_ONLY builds the executable without a test of the same name, for
# callers that add several tests running it with different arguments.
function (pt_add_cxx_test)
  cmake_parse_arguments(arg "EXECUTABLE_ONLY" "NAME" "SOURCES;LIBS;ARGS;LABELS" ${ARGN})
  add_executable(${arg_NAME} ${arg_SOURCES})
  target_link_libraries(${arg_NAME} PRIVATE PT::Rendering PT::Filters ${arg_LIBS})
  target_include_directories(${arg_NAME} PRIVATE "${PT_TESTING_SOURCE_DIR}") # ptTestSupport.h
  if (arg_LIBS)
    vtk_module_autoinit(TARGETS ${arg_NAME} MODULES ${arg_LIBS})
  endif ()
  set_target_properties(${arg_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin/tests")
  if (NOT arg_EXECUTABLE_ONLY)
    add_test(NAME ${arg_NAME} COMMAND ${arg_NAME} ${arg_ARGS})
    set_tests_properties(${arg_NAME} PROPERTIES SKIP_RETURN_CODE 125 LABELS "${arg_LABELS}")
  endif ()
endfunction ()

# One folder per area. The plugin's, ptrender's and the benchmark's tests
# only when those are built (PT_BUILD_PLUGIN, PT_BUILD_PTRENDER,
# PT_BUILD_BENCHMARK); Accuracy and Ordering leave out their cases that
# need ptrender or are benchmarks.
set(pt_test_areas Setup Algorithms Filters Ordering Rendering Reference Accuracy Python Install
  Stress)
if (NOT PT_SANITIZE)
  list(APPEND pt_test_areas Sanitizer) # a sanitized tree does not build another
endif ()
if (PT_BUILD_PLUGIN)
  list(APPEND pt_test_areas ParaView)
endif ()
if (PT_BUILD_PTRENDER)
  list(APPEND pt_test_areas CommandLine)
endif ()
if (PT_BUILD_BENCHMARK)
  list(APPEND pt_test_areas Benchmark)
endif ()
list(APPEND pt_test_areas Fuzz) # with PT_FUZZ only the target ptfuzz, else its test
foreach (area IN LISTS pt_test_areas)
  add_subdirectory(${area})
endforeach ()
