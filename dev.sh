#!/usr/bin/env bash
# PartAware developer script: the README's two commands.
#   ./dev.sh demo    install what is missing, build, run the main job on a bundled mesh -> out/
#   ./dev.sh test    install what is missing, build, run every test (ctest)
#   ./dev.sh figures install what is missing, build, write the paper's figures -> out/figures
#                    (./dev.sh figures --readme also refreshes the README's copies in
#                    Examples/Images)
#   ./dev.sh build   install what is missing and build only
#   ./dev.sh deps    install the Debian packages only
# Environment: BUILD_DIR (default build), JOBS (default nproc), BUILD_TYPE (default Release),
#   CMAKE_ARGS (extra configure arguments).
set -euo pipefail
cd "$(dirname "$0")"
ROOT=$(pwd)
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
BUILD_TYPE=${BUILD_TYPE:-Release}

# Debian 12 packages: compilers and build tools, VTK 9.1 with Python, Eigen, Boost.Graph,
# GoogleTest, Embree (fast ray casting), Xvfb (rendering without a display), CGAL (benchmark
# comparison only), clang + compiler-rt (fuzzing and sanitizers), Dask distributed (the
# `dask scheduler` / `dask worker` commands and LocalCluster of `python3 -m partaware.batch`;
# psutil, which it depends on, gives the batch rows their peak memory).
PACKAGES=(build-essential cmake g++ libvtk9-dev python3-vtk9 libeigen3-dev libboost-graph-dev
  libgtest-dev libembree-dev xvfb xauth libcgal-dev libgmp-dev libmpfr-dev clang
  libclang-rt-14-dev python3-dask python3-distributed python3-psutil)

deps() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "dev.sh: installing ${missing[*]}"
  local SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
  deps
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" \
    -DPython3_EXECUTABLE=/usr/bin/python3 ${CMAKE_ARGS:-}
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

# Run a command with an X server: directly when DISPLAY is set, else under xvfb-run.
with_display() {
  if [ -n "${DISPLAY:-}" ]; then
    "$@"
  else
    xvfb-run -a -s "-screen 0 1920x1080x24" "$@"
  fi
}

demo() {
  build
  mkdir -p out
  local tool="$BUILD_DIR/bin/partaware" mesh=Data/t_shape.off
  local view=(--up z --view -y --size 600x600)
  "$tool" info "$mesh" | tee out/t_shape_info.txt
  # Fig. 1: distance from a face low on the post's front, under three metrics
  for metric in geodesic geodesic-angular segmentation; do
    with_display "$tool" distance "$mesh" --source-near 0,-0.5,0.3 --metric "$metric" \
      --out "out/t_shape_distance_$metric.vtp" --png "out/t_shape_distance_$metric.png" "${view[@]}"
  done
  with_display "$tool" render out/t_shape_distance_geodesic.vtp \
    out/t_shape_distance_geodesic-angular.vtp out/t_shape_distance_segmentation.vtp \
    --array PartAwareDistance --out out/t_shape_distances.png --up z --view -y --size 500x500
  # the main job: segmentation with the part-aware metric
  with_display "$tool" segment "$mesh" --parts 2 --seg out/t_shape.seg --out out/t_shape_parts.vtp \
    --png out/t_shape_parts.png "${view[@]}"
  echo "dev.sh: results in out/ (t_shape.seg, t_shape_parts.vtp/.png, t_shape_distances.png, ...)"
  write_figures
}

# The paper's figures (Figs. 1, 3, 6, 7, 9; Examples/Cxx/PaperFigures.cxx) -> out/figures; the
# benchmark figures need ../shared/psb (or PARTAWARE_PSB_DIR) and are skipped without it.
write_figures() {
  local readme=()
  if [ "${1:-}" = "--readme" ]; then readme=(--small Examples/Images --small-width 800); fi
  with_display "$BUILD_DIR/bin/PaperFigures" --data Data --out out/figures "${readme[@]}"
}

run_tests() {
  build
  cd "$BUILD_DIR"
  with_display ctest --output-on-failure -j "$JOBS" ${CTEST_ARGS:-}
}

case "${1:-}" in
  deps) deps ;;
  build) build ;;
  demo) demo ;;
  figures) build; write_figures "${2:-}" ;;
  test) run_tests ;;
  *) echo "usage: ./dev.sh demo|test|figures [--readme]|build|deps" >&2; exit 2 ;;
esac
