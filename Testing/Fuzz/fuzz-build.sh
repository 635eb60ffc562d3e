#!/usr/bin/env bash
# The fuzz target built and run for CI: configures BUILD_DIR with clang and
# -DPT_FUZZ=ON (no plugin, no benchmark), builds ptfuzz (and the two VTK
# modules it links, instrumented), then runs it over a copy of the seed
# corpus for PT_FUZZ_RUNS inputs (default 20000: 98 s here, and about 2
# minutes to build on two cores), from a fixed seed (PT_FUZZ_SEED, default
# 1). The seed does not make runs the same on every machine: libFuzzer
# mutates with values it saw compared, addresses among them, which the
# address layout changes, so each run explores differently (CI found
# corpus/crash_vtk_cells_keyword.txt where a run here did not). Any crash,
# sanitizer report or hang (over 10 s an input) fails, and libFuzzer leaves
# the input as BUILD_DIR/crash-* and prints it in base64 (add it to
# Testing/Fuzz/corpus/ with the fix).
#
# usage: fuzz-build.sh SOURCE_DIR BUILD_DIR CORPUS_DIR [libFuzzer args]
# Exit status: 0 pass, 1 fail, 125 skip (no clang++ or no libFuzzer runtime).
set -euo pipefail
src=$1
bin=$2
corpus=$3
shift 3
if ! command -v clang++ >/dev/null || ! command -v clang >/dev/null; then
  echo "SKIP: clang/clang++ not found (.ci/setup-debian installs clang and libclang-rt-14-dev)"
  exit 125
fi
if [ ! -e "$(clang++ -print-resource-dir)/lib/linux/libclang_rt.fuzzer-x86_64.a" ]; then
  echo "SKIP: no libFuzzer runtime (libclang_rt.fuzzer-x86_64.a: Debian's libclang-rt-14-dev)"
  exit 125
fi
mkdir -p "$bin"
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$src" -B "$bin" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DPT_FUZZ=ON \
  -DPT_BUILD_PLUGIN=OFF -DPT_BUILD_BENCHMARK=OFF "${launcher[@]}" \
  >"$bin.configure.log" 2>&1 || { cat "$bin.configure.log"; exit 1; }
cmake --build "$bin" --target ptfuzz
# The corpus grows in a copy; the seeds in the repository stay as they are.
work="$bin/corpus"
rm -rf "$work"
mkdir -p "$work"
cp "$corpus"/* "$work"/
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:print_summary=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd "$bin"
./bin/ptfuzz -runs="${PT_FUZZ_RUNS:-20000}" -seed="${PT_FUZZ_SEED:-1}" -timeout=10 -rss_limit_mb=4096 -max_len=4096 \
  -print_final_stats=1 "$@" "$work"
