# The benchmark's smoke test: ptbench.py in its tiny mode (one small generated
# scene, 2 methods, 3 orbit frames, 64x64), then --verify checks that the CSV,
# the JSON, the PNG charts and the scene files are there and well formed. No
# timing is asserted. Needs no data from ../shared/data. The real runs are by
# hand (README.md next to this file).
set(pt_bench_output "${PT_TEST_OUTPUT_DIR}/Benchmark")
add_test(NAME BenchmarkSmoke
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/ptbench.py"
    --tiny --verify
    --output-dir "${pt_bench_output}/results"
    --cache-dir "${pt_bench_output}/cache")
set_tests_properties(BenchmarkSmoke PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}"
  LABELS "benchmark"
  TIMEOUT 300)

# The recipes of the benchmark's non-convex meshes (ptbench_meshes: 1-to-8 midpoint
# subdivision, threshold, convexity) on a small generated binary star: no data needed.
add_test(NAME BenchmarkMeshes
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPTBenchMeshes.py")
set_tests_properties(BenchmarkMeshes PROPERTIES
  ENVIRONMENT "${PT_PYTHON_TEST_ENV}"
  LABELS "benchmark"
  TIMEOUT 120)
