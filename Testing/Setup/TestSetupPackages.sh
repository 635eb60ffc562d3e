#!/usr/bin/env bash
# Guards .ci/setup-debian's package list: every file the build, the tests
# and the demo use must be owned by a package that installing the list
# (without recommends, as the script does) would bring in. A machine that
# already has such a package for another reason cannot hide its absence
# from the list: the check is against the list's dependency closure, not
# against what is installed.
#
# usage: TestSetupPackages.sh SETUP_SCRIPT
# Exit status: 0 pass, 1 fail (naming each file and the package it needs),
# 125 skip (not a Debian system).
set -uo pipefail
setup=$1
if ! command -v dpkg-query >/dev/null || ! command -v apt-cache >/dev/null; then
  echo "SKIP: not a Debian system (no dpkg-query / apt-cache)"
  exit 125
fi
mapfile -t packages < <(bash "$setup" --list)
[ ${#packages[@]} -gt 0 ] || { echo "FAIL: $setup --list printed no packages"; exit 1; }
echo "packages listed: ${packages[*]}"
status=0
for bad in libvtk9-dev python3-vtk9; do
  if printf '%s\n' "${packages[@]}" | grep -qx "$bad"; then
    echo "FAIL: $bad is listed: it conflicts with python3-paraview and removes it"
    status=1
  fi
done

norec=--no-recommends
grep -q -- '--no-install-recommends' "$setup" || norec=
closure=$(apt-cache depends --recurse $norec --no-suggests --no-conflicts --no-breaks \
            --no-replaces --no-enhances "${packages[@]}" 2>/dev/null | grep -v '^ ' | tr -d '<>' | sort -u)
[ -n "$closure" ] || { echo "FAIL: apt-cache depends gave no closure for the list"; exit 1; }
echo "closure: $(wc -l <<<"$closure") packages${norec:+ (without recommends)}"

# The files used: one of ParaView's CMake package's imports per directory
# (configure needs them all; they come from a handful of packages), the
# tools the tests run, the headers ParaView's CMake config asks for, and the
# Python modules the tests import with /usr/bin/python3.
files=()
for c in cmake ninja g++ clang++ xvfb-run xauth Xvfb mpiexec pvbatch pvpython; do
  p=$(command -v "$c") && files+=("$p") || { echo "FAIL: $c is not on PATH"; status=1; }
done
# libFuzzer's runtime, which the fuzz target (Testing/Fuzz) links.
p="$(clang++ -print-resource-dir 2>/dev/null)/lib/linux/libclang_rt.fuzzer-x86_64.a"
[ -e "$p" ] && files+=("$p") || { echo "FAIL: libclang_rt.fuzzer-x86_64.a not found"; status=1; }
files+=(/usr/bin/python3)
while read -r f; do files+=("$f"); done < <(
  cat /usr/lib/*/cmake/paraview-5.11/*-targets-*.cmake /usr/lib/*/cmake/paraview-5.11/vtk/*-targets-*.cmake 2>/dev/null |
  sed -n 's|.*IMPORTED_LOCATION[A-Z_]* "${_IMPORT_PREFIX}\([^"]*\)".*|/usr\1|p' | sort -u |
  awk -F/ '{d=$0; sub("/[^/]*$", "", d); if (!(d in seen)) {seen[d]=1; print}}')
for h in mpi.h GL/glew.h; do
  p=$(find /usr/include /usr/lib/x86_64-linux-gnu/openmpi/include -path "*/$h" -print -quit 2>/dev/null)
  [ -n "$p" ] && files+=("$p") || { echo "FAIL: header $h not found"; status=1; }
done
while read -r f; do files+=("$f"); done < <(/usr/bin/python3 -c '
import numpy, matplotlib, vtkmodules.vtkCommonCore as c
print(numpy.__file__); print(matplotlib.__file__); print(c.__file__)' 2>/dev/null)
# The ParaView plugin's help pages (Plugin/CMakeLists.txt): Qt's xmlpatterns,
# Qt5Help's CMake package and the qhelpgenerator it names.
for f in /usr/lib/qt5/bin/xmlpatterns /usr/lib/x86_64-linux-gnu/cmake/Qt5Help/Qt5HelpConfig.cmake \
         /usr/lib/qt5/bin/qhelpgenerator; do
  [ -e "$f" ] && files+=("$f") || { echo "FAIL: $f (the plugin's help pages) is absent"; status=1; }
done

checked=0
for f in "${files[@]}"; do
  real=$(readlink -f "$f")
  owner=$(dpkg-query -S "$real" 2>/dev/null | head -1 | cut -d: -f1)
  if [ -z "$owner" ]; then
    echo "FAIL: $f ($real) belongs to no Debian package: nothing would install it"
    status=1
    continue
  fi
  checked=$((checked + 1))
  if ! grep -qx "$owner" <<<"$closure"; then
    echo "FAIL: $f is owned by $owner, which $setup's list does not bring in"
    status=1
  fi
done
echo "files checked: $checked"
[ $status -eq 0 ] && echo "PASS: every file used is in the list's dependency closure"
exit $status
