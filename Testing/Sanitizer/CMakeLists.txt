# The project built again with AddressSanitizer and UndefinedBehaviorSanitizer
# (PT_SANITIZE=address,undefined, no plugin, no benchmark) in
# Testing/Temporary/Sanitized, and its unit, filter, reference and
# command-line tests run there (sanitized-build.sh). Several minutes: the
# whole project is compiled again.
add_test(NAME SanitizedBuild
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/sanitized-build.sh"
    "${CMAKE_SOURCE_DIR}" "${PT_TEST_OUTPUT_DIR}/Sanitized")
set_tests_properties(SanitizedBuild PROPERTIES LABELS "sanitize" TIMEOUT 2700 RUN_SERIAL TRUE)
