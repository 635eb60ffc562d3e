# The stress suite (issue #12, TestStress.py): hard inputs generated in
# memory (non-finite and extreme values, bad ids, degenerate and sliver
# cells, cameras on vertices and face planes, inside, far and wide, clipping
# slabs, big grids), every method and ordering (and the blend modes where
# cheap) against the exact reference or one clear error, the input
# unmodified. One test per group; images of failures in
# Testing/Temporary/Stress/<group>/.
foreach (group IN ITEMS values ids cells cameras clipping large)
  add_test(NAME Stress_${group}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestStress.py"
      --output-dir "${PT_TEST_OUTPUT_DIR}/Stress" ${group})
  if (group STREQUAL "large")
    # 1.3 and 4.4 million tetrahedra made in memory; CI runs it (every label).
    set_tests_properties(Stress_${group} PROPERTIES LABELS "stress-large" TIMEOUT 900
      RUN_SERIAL TRUE)
  else ()
    set_tests_properties(Stress_${group} PROPERTIES LABELS "stress;rendering" TIMEOUT 600)
  endif ()
  set_tests_properties(Stress_${group} PROPERTIES ENVIRONMENT "${PT_PYTHON_TEST_ENV}")
endforeach ()
