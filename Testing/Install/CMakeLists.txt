# The install tree: cmake --install into a temporary prefix, a downstream
# CMake project built against it (Downstream/), the installed Python package
# and ptrender, with no path into the build tree (TestInstall.py says what
# is checked). Installs the build as it is: run after the build.
set(pt_install_args)
if (PT_BUILD_PLUGIN)
  list(APPEND pt_install_args --plugin)
endif ()
if (PT_BUILD_PTRENDER)
  list(APPEND pt_install_args --ptrender)
endif ()
add_test(NAME InstallTree
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestInstall.py"
    --build-dir "${CMAKE_BINARY_DIR}"
    --work-dir "${PT_TEST_OUTPUT_DIR}/Install"
    --python "${Python3_EXECUTABLE}"
    ${pt_install_args})
set_tests_properties(InstallTree PROPERTIES LABELS "install" TIMEOUT 600)
