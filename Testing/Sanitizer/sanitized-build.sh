#!/usr/bin/env bash
# The project built with AddressSanitizer and UndefinedBehaviorSanitizer
# (PT_SANITIZE=address,undefined) in BUILD_DIR, and its unit, filter,
# reference and command-line tests run there: any invalid memory access,
# use after free or undefined behaviour in the project's code aborts the
# test that met it. VTK, ParaView and Mesa are not instrumented.
#
# usage: sanitized-build.sh SOURCE_DIR BUILD_DIR [ctest args]
set -euo pipefail
src=$1
bin=$2
shift 2
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$src" -B "$bin" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPT_SANITIZE=address,undefined -DPT_BUILD_PLUGIN=OFF -DPT_BUILD_BENCHMARK=OFF \
  "${launcher[@]}" >"$bin.configure.log" 2>&1 || { cat "$bin.configure.log"; exit 1; }
cmake --build "$bin"
# Leaks are not checked (VTK's and Mesa's singletons live to exit). The
# Python drivers of the command-line tests import the instrumented
# modules, so the ASan runtime is preloaded into every process.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:print_summary=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
LD_PRELOAD="$(g++ -print-file-name=libasan.so)"
export LD_PRELOAD
ctest --test-dir "$bin" -L "unit|filters|reference|cli" -LE "large|paraview|install|setup|python" \
  --output-on-failure "$@"
