#!/usr/bin/env bash
# Installs the build into a fresh prefix, then uses it as a user would, from another folder:
# a CMake project built against it with find_package(Pivot), the installed pivot command on the
# installed scenes, and the installed Python module.
# Usage: install_and_consume.sh BUILD_DIR SOURCE_DIR PYTHON PYTHON_MODULE(ON|OFF) CXX CXX_FLAGS
# (the compiler and the flags the libraries were built with that a program needs too, such as
# the sanitizers')
set -euo pipefail
build=$1
src=$2
python=$3
module=$4
cxx=$5
flags=$6
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log"
cd "$tmp"

# The command and its data: nothing from the source or build tree.
"$prefix/bin/pivot" --help >/dev/null
"$prefix/bin/pivot" check "$prefix/share/pivot/scenes/one_passage.json" >/dev/null

cmake -S "$src/tests/install/consumer" -B consumer -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$flags" \
  >"$tmp/configure.log" || { cat "$tmp/configure.log"; exit 1; }
cmake --build consumer -j 2 >"$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
out=$(./consumer/consumer "$prefix/share/pivot/scenes/one_passage.json")
echo "$out"
case "$out" in *"one_passage: solved, 1 regrasps, valid, drawn 160x100"*) ;; *) echo "unexpected: $out"; exit 1 ;; esac

if [ "$module" = ON ]; then
  PYTHONPATH=$(echo "$prefix"/lib/python3*/dist-packages) "$python" -c "
import pivot
s = pivot.load_scene('$prefix/share/pivot/scenes/open_room.json')
print('python:', pivot.__file__.startswith('$prefix'), s.name)
" | grep -q "python: True open_room" || { echo "the installed Python module did not load"; exit 1; }
else
  echo "SKIPPED: the Python module is not built (PIVOT_PYTHON=OFF)"
fi
