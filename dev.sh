#!/usr/bin/env bash
# PartAware developer script: the README's two commands.
#   ./dev.sh demo    install what is missing, build, run the main job on a bundled mesh -> out/
#   ./dev.sh test    install what is missing, build, run every test (ctest)
#   ./dev.sh figures install what is missing, build, write the paper's figures -> out/figures
#                    (./dev.sh figures --readme also refreshes the README's copies in
#                    Examples/Images)
#   ./dev.sh build   install what is missing and build only
#   ./dev.sh deps    install the Debian packages only
#   ./dev.sh paraview build the ParaView plugin and run the whole suite plus the plugin's
#                    pvpython tests against ParaView 5.11's own VTK, in a separate Debian 12
#                    root (made on the first run, reused after; needs root or sudo)
#   ./dev.sh paraview-shell [CMD...]  run CMD (default: a shell) in that root
# Environment: BUILD_DIR (default build), JOBS (default nproc), BUILD_TYPE (default Release),
#   CMAKE_ARGS (extra configure arguments); for paraview: PARAVIEW_ROOT (default
#   build-paraview/root), PARTAWARE_PSB_DIR (default ../shared/psb), CTEST_ARGS.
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

# Installs the packages given (default: PACKAGES) that are missing.
deps() {
  local wanted=("$@") missing=()
  [ ${#wanted[@]} -gt 0 ] || wanted=("${PACKAGES[@]}")
  for p in "${wanted[@]}"; do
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
    # -noreset: the server stays up between clients (parallel tests connect and leave)
    xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" "$@"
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

# ---------------------------------------------------------------------------------------------
# ./dev.sh paraview. Debian 12's ParaView 5.11 carries its own VTK 9.2, and python3-paraview
# conflicts with python3-vtk9 (both ship `vtkmodules`), so the plugin is built and tested in a
# separate Debian 12 root, made by debootstrap under PARAVIEW_ROOT (ignored by git) and reused by
# later runs. Three stages run this script:
#   paraview            (the user)  installs debootstrap, enters a private mount namespace as root
#   _paraview-namespace (root)      makes the root, mounts the checkout read-only at /partaware
#                                   and the benchmark read-only at /psb, chroots
#   _paraview-root      (in root)   installs ParaView and the build packages, builds the project
#                                   with -DPARTAWARE_BUILD_PARAVIEW_PLUGIN=ON in /build/partaware
#                                   (inside the root), runs the whole ctest suite there
# The mounts belong to the namespace, so they vanish when the command ends, Ctrl-C included.
PARAVIEW_ROOT=${PARAVIEW_ROOT:-build-paraview/root}
PARAVIEW_PACKAGES=(paraview paraview-dev python3-paraview libopenmpi-dev
  build-essential cmake g++ python3-dev libeigen3-dev libboost-graph-dev libgtest-dev libembree-dev
  xvfb xauth python3-dask python3-distributed python3-psutil
  libdouble-conversion-dev liblz4-dev liblzma-dev zlib1g-dev libexpat1-dev libxml2-dev libpng-dev
  libjpeg-dev libtiff-dev libfreetype-dev libglew-dev libgl2ps-dev libx11-dev libgl-dev)

# paraview [COMMAND...]: with no command, the ParaView pass; with one (./dev.sh paraview-shell),
# that command runs in the root, with the mounts, e.g. to rerun one test in /build/partaware.
paraview() {
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if ! command -v sudo >/dev/null; then
      echo "dev.sh paraview: needs root or sudo (debootstrap, mount and chroot)" >&2
      exit 1
    fi
    sudo=(sudo)
  fi
  deps debootstrap
  local root psb
  root=$(realpath -m "$PARAVIEW_ROOT")
  psb=$(realpath -m "${PARTAWARE_PSB_DIR:-$ROOT/../shared/psb}")
  "${sudo[@]}" env PARAVIEW_ROOT="$root" PARTAWARE_PSB_DIR="$psb" JOBS="$JOBS" \
    BUILD_TYPE="$BUILD_TYPE" CTEST_ARGS="${CTEST_ARGS:-}" \
    unshare --mount --propagation private -- "$ROOT/dev.sh" _paraview-namespace "$@"
}

# The Debian mirror matching `pattern` in the host's apt sources, else `fallback`.
debian_mirror() {
  local pattern=$1 fallback=$2 m
  m=$(grep -hoE "https?://[^ ]+/${pattern}/?( |$)" /etc/apt/sources.list.d/debian.sources \
    /etc/apt/sources.list 2>/dev/null | head -n 1 | tr -d ' ')
  echo "${m:-$fallback}"
}

# Makes the Debian 12 root `r` unless it is complete (its stamp file exists); a half-made root
# from an interrupted run is made again.
make_paraview_root() {
  local r=$1
  [ -e "$r/etc/partaware-root" ] && return 0
  local mirror security
  mirror=$(debian_mirror debian http://deb.debian.org/debian)
  security=$(debian_mirror debian-security http://deb.debian.org/debian-security)
  echo "dev.sh paraview: making the Debian 12 root $r from $mirror"
  rm -rf "$r.partial"
  mkdir -p "$(dirname "$r")"
  if ! debootstrap --variant=minbase bookworm "$r.partial" "$mirror" >"$r.log" 2>&1; then
    tail -n 20 "$r.log" >&2
    echo "dev.sh paraview: debootstrap failed (log: $r.log)" >&2
    exit 1
  fi
  rm -f "$r.partial/etc/apt/sources.list"
  printf '%s\n' "Types: deb" "URIs: $mirror" "Suites: bookworm bookworm-updates" \
    "Components: main" "Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg" "" \
    "Types: deb" "URIs: $security" "Suites: bookworm-security" "Components: main" \
    "Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg" \
    >"$r.partial/etc/apt/sources.list.d/debian.sources"
  # the host's Acquire settings (proxy, snapshot validity) apply in the root too
  local f
  for f in $(grep -l '^Acquire::' /etc/apt/apt.conf.d/* 2>/dev/null); do
    cp "$f" "$r.partial/etc/apt/apt.conf.d/"
  done
  echo "PartAware's ParaView root (./dev.sh paraview)" >"$r.partial/etc/partaware-root"
  rm -rf "$r"
  mv "$r.partial" "$r"
  mv "$r.log" "$r/var/log/partaware-debootstrap.log"
}

paraview_namespace() {
  local r=$PARAVIEW_ROOT command=("$@")
  [ ${#command[@]} -gt 0 ] || command=(/partaware/dev.sh _paraview-root)
  make_paraview_root "$r"
  mount -t proc proc "$r/proc"
  mount --rbind /dev "$r/dev"
  mount --rbind /sys "$r/sys"
  cp /etc/resolv.conf "$r/etc/resolv.conf" 2>/dev/null || true
  mkdir -p "$r/partaware" "$r/psb"
  mount --bind "$ROOT" "$r/partaware"
  mount -o remount,bind,ro "$r/partaware"
  if [ -d "$PARTAWARE_PSB_DIR" ]; then
    mount --bind "$PARTAWARE_PSB_DIR" "$r/psb"
    mount -o remount,bind,ro "$r/psb"
  else
    echo "dev.sh paraview: no benchmark at $PARTAWARE_PSB_DIR; the tests that need it skip"
  fi
  chroot "$r" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM="${TERM:-dumb}" \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    JOBS="$JOBS" BUILD_TYPE="$BUILD_TYPE" CTEST_ARGS="$CTEST_ARGS" "${command[@]}"
}

paraview_root() {
  local log=/var/log/partaware-packages.log
  if ! deps "${PARAVIEW_PACKAGES[@]}" >"$log" 2>&1; then
    tail -n 30 "$log" >&2
    echo "dev.sh paraview: installing the packages in the root failed (log: $log in the root)" >&2
    exit 1
  fi
  grep '^dev.sh: installing' "$log" || true
  local build=/build/partaware
  cmake -S /partaware -B "$build" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" \
    -DPython3_EXECUTABLE=/usr/bin/python3 -DPARTAWARE_BUILD_PARAVIEW_PLUGIN=ON \
    -DPARTAWARE_BUILD_BENCHMARKS=OFF -DPARTAWARE_PSB_DIR=/psb
  cmake --build "$build" -j "$JOBS"
  cd "$build"
  with_display ctest --output-on-failure -j "$JOBS" ${CTEST_ARGS:-}
}

case "${1:-}" in
  deps) deps ;;
  build) build ;;
  demo) demo ;;
  figures) build; write_figures "${2:-}" ;;
  test) run_tests ;;
  paraview) paraview ;;
  paraview-shell) shift; [ $# -gt 0 ] || set -- bash; paraview "$@" ;;
  _paraview-namespace) shift; paraview_namespace "$@" ;;
  _paraview-root) paraview_root ;;
  *) echo "usage: ./dev.sh demo|test|figures [--readme]|build|deps|paraview|paraview-shell [CMD...]" >&2; exit 2 ;;
esac
