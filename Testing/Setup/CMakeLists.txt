# .ci/setup-debian's package list against what the build and tests use
# (TestSetupPackages.sh says how). Needs no display.
add_test(NAME SetupPackages
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestSetupPackages.sh"
    "${PROJECT_SOURCE_DIR}/.ci/setup-debian")
set_tests_properties(SetupPackages PROPERTIES
  SKIP_RETURN_CODE 125 LABELS "setup" TIMEOUT 120)
