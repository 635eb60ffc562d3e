# The fuzz target of the project's parsers (ptFuzzReaders.cxx says what it
# feeds): ptrender's tf.json and camera.json, its command line, and the mesh
# path (a .vtk or .vtu read as ptrender reads it, tetrahedralized, extracted,
# traced by the reference).
#
# -DPT_FUZZ=ON with clang (CMAKE_CXX_COMPILER=clang++) builds `ptfuzz`,
# libFuzzer with AddressSanitizer and UndefinedBehaviorSanitizer, the
# project's own code instrumented (the top-level CMakeLists.txt adds
# -fsanitize=fuzzer-no-link,address,undefined); VTK is GCC's, linked as is.
# Without PT_FUZZ the test FuzzReaders (label `fuzz`) builds such a tree in
# Testing/Temporary/Fuzz and runs ptfuzz on the seed corpus (corpus/) for a
# fixed number of inputs (fuzz-build.sh).
if (PT_FUZZ)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PT_FUZZ needs clang (libFuzzer): configure with "
      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif ()
  set(ptrender_dir "${PROJECT_SOURCE_DIR}/Rendering/ptrender")
  add_executable(ptfuzz ptFuzzReaders.cxx
    "${ptrender_dir}/ptDeclaredSizes.cxx"
    "${ptrender_dir}/ptDiagnostics.cxx"
    "${ptrender_dir}/ptHelp.cxx"
    "${ptrender_dir}/ptInput.cxx"
    "${ptrender_dir}/ptOptions.cxx"
    "${ptrender_dir}/ptScene.cxx")
  target_include_directories(ptfuzz PRIVATE "${ptrender_dir}")
  target_compile_options(ptfuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(ptfuzz PRIVATE -fsanitize=fuzzer)
  target_link_libraries(ptfuzz PRIVATE PT::Rendering PT::Filters
    VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOImage VTK::IOLegacy VTK::IOXML
    VTK::RenderingCore VTK::cli11 VTK::nlohmannjson VTK::vtksys)
  set_target_properties(ptfuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  return ()
endif ()

add_test(NAME FuzzReaders
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/fuzz-build.sh"
    "${PROJECT_SOURCE_DIR}" "${PT_TEST_OUTPUT_DIR}/Fuzz" "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
set_tests_properties(FuzzReaders PROPERTIES LABELS "fuzz" TIMEOUT 2700 RUN_SERIAL TRUE
  SKIP_RETURN_CODE 125)
