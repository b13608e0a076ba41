#!/usr/bin/env bash
# Usage: run_install_test.sh BUILD_DIR SOURCE_DIR
# Installs the build into a temporary prefix, builds the downstream project against it with
# find_package(PartAware), runs it, and imports the installed Python package.
set -euo pipefail
build=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$src/Testing/Install" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$tmp/build" -j 2 >/dev/null
"$tmp/build/downstream"
PYTHONPATH="$tmp/prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
  "import partaware; d = partaware.vtkPartAwareDistance(); print('python: ok', d.GetClassName())"
"$tmp/prefix/bin/partaware" --version
