#!/usr/bin/env bash
# Usage: run_install_test.sh BUILD_DIR SOURCE_DIR VTK_DIR
# Installs the build into a temporary prefix, builds the downstream project against it with
# find_package(PartAware) and nothing else (no VTK_DIR), checks that it found the VTK the build
# used (VTK_DIR: Debian's VTK, or ParaView's for the plugin build), runs it, and imports the
# installed Python package from the folder PartAwareConfig.cmake names.
set -euo pipefail
build=$1
src=$2
vtk_dir=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$src/Testing/Install" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
{ read -r found_vtk; read -r python_dir; } <"$tmp/build/found.txt"
if [ "$(realpath -m "$found_vtk")" != "$(realpath -m "$vtk_dir")" ]; then
  echo "downstream: found VTK at '$found_vtk', PartAware was built against '$vtk_dir'" >&2
  exit 1
fi
cmake --build "$tmp/build" -j 2 >/dev/null
"$tmp/build/downstream"
PYTHONPATH="$python_dir" /usr/bin/python3 -c \
  "import partaware; d = partaware.vtkPartAwareDistance(); print('python: ok', d.GetClassName())"
"$tmp/prefix/bin/partaware" --version
