#!/usr/bin/env bash
# PartAware developer script: the README's two commands, on Debian 12 (bookworm) or 13 (trixie).
#   ./dev.sh demo    install what is missing, build, run the main job on a bundled mesh -> out/
#   ./dev.sh test    install what is missing, build, run every test (ctest)
#   ./dev.sh figures install what is missing, build, write the paper's figures -> out/figures
#                    (./dev.sh figures --readme also refreshes the README's copies in
#                    Examples/Images)
#   ./dev.sh build   install what is missing and build only
#   ./dev.sh deps    install the Debian packages only
# In a separate Debian root (made by debootstrap on the first run, reused after; needs root or
# sudo), with the checkout mounted read-only:
#   ./dev.sh debian 12|13 [test|demo]  `./dev.sh test` (default) or `demo` on a fresh Debian 12
#                    or 13, with that release's VTK and Embree (the build and out/ stay in the root)
#   ./dev.sh paraview [12|13]  build the ParaView plugin and run the whole suite plus the
#                    plugin's pvpython tests against that release's ParaView (12: 5.11, 13: 5.13)
#                    and its own VTK; default: the host's release, else 13
#   ./dev.sh debian-shell 12|13 [CMD...], ./dev.sh paraview-shell [12|13] [CMD...]
#                    run CMD (default: a shell) in that root
# Environment: BUILD_DIR (default build), OUT_DIR (default out), JOBS (default nproc),
#   BUILD_TYPE (default Release), CMAKE_ARGS (extra configure arguments); for the roots:
#   PARTAWARE_ROOTS (default build-roots), PARTAWARE_PSB_DIR (default ../shared/psb), CTEST_ARGS.
set -euo pipefail
cd "$(dirname "$0")"
ROOT=$(pwd)
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
BUILD_TYPE=${BUILD_TYPE:-Release}
OUT_DIR=${OUT_DIR:-out}

# The Debian release this runs on (12, 13, ...), from /etc/os-release; empty elsewhere.
debian_release() {
  local id="" version=""
  if [ -r /etc/os-release ]; then
    id=$(. /etc/os-release && echo "${ID:-}")
    version=$(. /etc/os-release && echo "${VERSION_ID:-}")
  fi
  if [ "$id" = debian ]; then echo "$version"; fi
}
RELEASE=$(debian_release)

# Packages, by the names that Debian 12 and 13 share: compilers and build tools, VTK with Python
# (9.1 on 12, 9.3 on 13), Eigen, Boost.Graph, GoogleTest, Embree (fast ray casting; 3 on 12, 4
# on 13), Spectra (header-only eigensolver of the diffusion distance), Xvfb (rendering without a
# display), CGAL (benchmark comparison only), clang and its
# runtime (fuzzing and sanitizers), Dask distributed (the `dask scheduler` / `dask worker`
# commands and LocalCluster of `python3 -m partaware.batch`; psutil, which it depends on, gives
# the batch rows their peak memory). Debian 13 adds pyvista (partaware.pyvista and its test).
PACKAGES=(build-essential cmake g++ libvtk9-dev python3-vtk9 libeigen3-dev libboost-graph-dev
  libgtest-dev libembree-dev libspectra-dev xvfb xauth libcgal-dev libgmp-dev libmpfr-dev clang
  libclang-rt-dev python3-dask python3-distributed python3-psutil)
if [ "${RELEASE:-0}" -ge 13 ] 2>/dev/null; then PACKAGES+=(python3-pyvista); fi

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
  case "$RELEASE" in
    12 | 13) ;;
    *) echo "dev.sh: supported and tested on Debian 12 and 13; trying their package names here" >&2 ;;
  esac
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
  local out=$OUT_DIR
  mkdir -p "$out"
  local tool="$BUILD_DIR/bin/partaware" mesh=Data/t_shape.off
  local view=(--up z --view -y --size 600x600)
  "$tool" info "$mesh" | tee "$out"/t_shape_info.txt
  # Fig. 1: distance from a face low on the post's front, under three metrics
  for metric in geodesic geodesic-angular segmentation; do
    with_display "$tool" distance "$mesh" --source-near 0,-0.5,0.3 --metric "$metric" \
      --out "$out/t_shape_distance_$metric.vtp" --png "$out/t_shape_distance_$metric.png" "${view[@]}"
  done
  with_display "$tool" render "$out"/t_shape_distance_geodesic.vtp \
    "$out"/t_shape_distance_geodesic-angular.vtp "$out"/t_shape_distance_segmentation.vtp \
    --array PartAwareDistance --out "$out"/t_shape_distances.png --up z --view -y --size 500x500
  # the main job: segmentation with the part-aware metric
  with_display "$tool" segment "$mesh" --parts 2 --seg "$out"/t_shape.seg --out "$out"/t_shape_parts.vtp \
    --png "$out"/t_shape_parts.png "${view[@]}"
  echo "dev.sh: results in $out/ (t_shape.seg, t_shape_parts.vtp/.png, t_shape_distances.png, ...)"
  write_figures
}

# The paper's figures (Figs. 1, 3, 6, 7, 9; Examples/Cxx/PaperFigures.cxx) -> out/figures; the
# benchmark figures need ../shared/psb (or PARTAWARE_PSB_DIR) and are skipped without it.
write_figures() {
  local readme=()
  if [ "${1:-}" = "--readme" ]; then readme=(--small Examples/Images --small-width 800); fi
  with_display "$BUILD_DIR/bin/PaperFigures" --data Data --out "$OUT_DIR/figures" "${readme[@]}"
}

run_tests() {
  build
  cd "$BUILD_DIR"
  run_ctest
}

# ctest under a display. With PARTAWARE_NO_SKIPS=1 (CI, and every root pass) a skipped test
# fails the run: a test skips only for something missing (a package, the benchmark), which
# must not pass unseen. Allowed: Python.TestPyVista where pyvista is not packaged (Debian 12)
# or cannot be installed (the ParaView roots: python3-paraview conflicts with python3-vtk9).
run_ctest() {
  local log=ctest-output.log status=0
  with_display ctest --output-on-failure -j "$JOBS" ${CTEST_ARGS:-} 2>&1 | tee "$log" || status=$?
  if [ "${PARTAWARE_NO_SKIPS:-0}" = 1 ]; then
    local allowed="" skipped
    if [ "$RELEASE" = 12 ] || [ "${PARTAWARE_ROOT_FLAVOUR:-}" = paraview ]; then
      allowed=Python.TestPyVista
    fi
    skipped=$(awk '/The following tests did not run:/{on=1; next} on && /\(Skipped\)/{print $3}' "$log" |
      grep -vxF "${allowed:-none}" || true)
    if [ -n "$skipped" ]; then
      echo "dev.sh: tests skipped (PARTAWARE_NO_SKIPS=1):" $skipped >&2
      status=1
    fi
  fi
  return "$status"
}

# ---------------------------------------------------------------------------------------------
# The Debian roots. `./dev.sh debian N` runs the README's commands on a fresh Debian N (12 or 13)
# made by debootstrap, with that release's own packages. `./dev.sh paraview N` builds the plugin
# against that release's ParaView (12: 5.11 with its VTK 9.2; 13: 5.13 with its VTK 9.3), which
# needs a root of its own: python3-paraview conflicts with python3-vtk9 (both ship `vtkmodules`).
# Each root lives under PARTAWARE_ROOTS (ignored by git) as debianN or debianN-paraview, and is
# reused by later runs. Three stages run this script:
#   debian | paraview    (the user)  installs debootstrap, enters a private mount namespace as root
#   _root-namespace      (root)      makes the root, mounts the checkout read-only at /partaware
#                                    and the benchmark read-only at /psb, chroots
#   _in-root-debian | _in-root-paraview  (in the root)  installs the packages, builds in
#                                    /build/partaware (inside the root), runs the tests
# The mounts belong to the namespace, so they vanish when the command ends, Ctrl-C included.
PARTAWARE_ROOTS=${PARTAWARE_ROOTS:-build-roots}
PARAVIEW_PACKAGES=(paraview paraview-dev python3-paraview libopenmpi-dev
  build-essential cmake g++ python3-dev libeigen3-dev libboost-graph-dev libgtest-dev libembree-dev
  libspectra-dev xvfb xauth python3-dask python3-distributed python3-psutil
  libdouble-conversion-dev liblz4-dev liblzma-dev zlib1g-dev libexpat1-dev libxml2-dev libpng-dev
  libjpeg-dev libtiff-dev libfreetype-dev libglew-dev libgl2ps-dev libx11-dev libgl-dev)

# The codename of Debian release N.
debian_codename() {
  case "$1" in
    12) echo bookworm ;;
    13) echo trixie ;;
    *) echo "dev.sh: Debian $1 is not supported (12 or 13)" >&2; exit 2 ;;
  esac
}

# in_root FLAVOUR RELEASE [COMMAND...]: with no command, the flavour's pass (debian: the README
# command in $ROOT_COMMAND, default test; paraview: the plugin pass); with one, that command runs
# in the root, with the mounts, e.g. to rerun one test in /build/partaware.
in_root() {
  local flavour=$1 release=$2
  shift 2
  debian_codename "$release" >/dev/null
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if ! command -v sudo >/dev/null; then
      echo "dev.sh $flavour: needs root or sudo (debootstrap, mount and chroot)" >&2
      exit 1
    fi
    sudo=(sudo)
  fi
  deps debootstrap
  local name=debian$release root psb
  [ "$flavour" = debian ] || name=debian$release-$flavour
  root=$(realpath -m "$PARTAWARE_ROOTS/$name")
  psb=$(realpath -m "${PARTAWARE_PSB_DIR:-$ROOT/../shared/psb}")
  "${sudo[@]}" env ROOT_DIR="$root" PARTAWARE_PSB_DIR="$psb" JOBS="$JOBS" \
    BUILD_TYPE="$BUILD_TYPE" CTEST_ARGS="${CTEST_ARGS:-}" ROOT_COMMAND="${ROOT_COMMAND:-test}" \
    unshare --mount --propagation private -- "$ROOT/dev.sh" _root-namespace "$flavour" "$release" "$@"
}

# The Debian mirror matching `pattern` in the host's apt sources, else `fallback`.
debian_mirror() {
  local pattern=$1 fallback=$2 m
  m=$(grep -hoE "https?://[^ ]+/${pattern}/?( |$)" /etc/apt/sources.list.d/debian.sources \
    /etc/apt/sources.list 2>/dev/null | head -n 1 | tr -d ' ')
  echo "${m:-$fallback}"
}

# make_root DIR RELEASE: makes the Debian root DIR unless it is complete (its stamp file exists);
# a half-made root from an interrupted run is made again.
make_root() {
  local r=$1 release=$2 codename
  [ -e "$r/etc/partaware-root" ] && return 0
  codename=$(debian_codename "$release")
  local mirror security
  mirror=$(debian_mirror debian http://deb.debian.org/debian)
  security=$(debian_mirror debian-security http://deb.debian.org/debian-security)
  rm -rf "$r.partial"
  mkdir -p "$(dirname "$r")"
  # a root takes 4-5 GB with its packages and build; a full disk fails deep inside dpkg instead
  local free_gb
  free_gb=$(($(df -Pk "$(dirname "$r")" | awk 'NR == 2 { print $4 }') / 1048576))
  if [ "$free_gb" -lt "${PARTAWARE_ROOT_MIN_GB:-6}" ]; then
    echo "dev.sh: making the root $r needs ${PARTAWARE_ROOT_MIN_GB:-6} GB free there; $free_gb GB free" >&2
    exit 1
  fi
  echo "dev.sh: making the Debian $release ($codename) root $r from $mirror"
  if ! debootstrap --variant=minbase "$codename" "$r.partial" "$mirror" >"$r.log" 2>&1; then
    tail -n 20 "$r.log" >&2
    echo "dev.sh: debootstrap failed (log: $r.log)" >&2
    exit 1
  fi
  rm -f "$r.partial/etc/apt/sources.list"
  printf '%s\n' "Types: deb" "URIs: $mirror" "Suites: $codename $codename-updates" \
    "Components: main" "Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg" "" \
    "Types: deb" "URIs: $security" "Suites: $codename-security" "Components: main" \
    "Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg" \
    >"$r.partial/etc/apt/sources.list.d/debian.sources"
  # the host's Acquire settings (proxy, snapshot validity) apply in the root too
  local f
  for f in $(grep -l '^Acquire::' /etc/apt/apt.conf.d/* 2>/dev/null); do
    cp "$f" "$r.partial/etc/apt/apt.conf.d/"
  done
  echo "PartAware's Debian $release root (./dev.sh debian|paraview $release)" \
    >"$r.partial/etc/partaware-root"
  rm -rf "$r"
  mv "$r.partial" "$r"
  mv "$r.log" "$r/var/log/partaware-debootstrap.log"
}

root_namespace() {
  local flavour=$1 release=$2 r=$ROOT_DIR
  shift 2
  local command=("$@")
  [ ${#command[@]} -gt 0 ] || command=(/partaware/dev.sh "_in-root-$flavour")
  make_root "$r" "$release"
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
    echo "dev.sh: no benchmark at $PARTAWARE_PSB_DIR; the tests that need it skip"
  fi
  chroot "$r" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM="${TERM:-dumb}" \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    JOBS="$JOBS" BUILD_TYPE="$BUILD_TYPE" CTEST_ARGS="$CTEST_ARGS" ROOT_COMMAND="$ROOT_COMMAND" \
    PARTAWARE_NO_SKIPS=1 "${command[@]}"
}

# In a root: installs `deps` quietly, keeping the log in the root.
root_deps() {
  local log=/var/log/partaware-packages.log
  if ! deps "$@" >"$log" 2>&1; then
    tail -n 30 "$log" >&2
    echo "dev.sh: installing the packages in the root failed (log: $log in the root)" >&2
    exit 1
  fi
  grep '^dev.sh: installing' "$log" || true
}

# In a Debian root: the README's command ($ROOT_COMMAND), built in /build/partaware, out/ in
# /build/out (the checkout is read-only there).
in_root_debian() {
  root_deps
  BUILD_DIR=/build/partaware OUT_DIR=/build/out CMAKE_ARGS="-DPARTAWARE_PSB_DIR=/psb" \
    PARTAWARE_PSB_DIR=/psb /partaware/dev.sh "$ROOT_COMMAND"
}

# Debian 13's paraview-dev 5.13.2+dfsg-3 exports targets naming its Python modules NAME.so,
# while python3-paraview installs them as NAME.cpython-3XX-...so, so find_package(ParaView) stops
# ("the imported target VTK::vtkCommonCorePython references the file ... but this file does not
# exist"). Links under the names CMake checks fix it (Python imports the installed names);
# where the names exist already (Debian 12) nothing is done. docs/paraview.md explains it.
link_paraview_python_modules() {
  local suffix f
  suffix=$(python3 -c 'import sysconfig; print(sysconfig.get_config_var("EXT_SUFFIX"))')
  for f in /usr/lib/python3/dist-packages/{vtkmodules,paraview/modules,paraview/incubator}/*"$suffix"; do
    [ -e "$f" ] || continue
    [ -e "${f%"$suffix"}.so" ] || ln -s "$(basename "$f")" "${f%"$suffix"}.so"
  done
}

in_root_paraview() {
  root_deps "${PARAVIEW_PACKAGES[@]}"
  link_paraview_python_modules
  local build=/build/partaware
  cmake -S /partaware -B "$build" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" \
    -DPython3_EXECUTABLE=/usr/bin/python3 -DPARTAWARE_BUILD_PARAVIEW_PLUGIN=ON \
    -DPARTAWARE_BUILD_BENCHMARKS=OFF -DPARTAWARE_PSB_DIR=/psb
  cmake --build "$build" -j "$JOBS"
  cd "$build"
  PARTAWARE_ROOT_FLAVOUR=paraview run_ctest
}

# The release argument of `paraview` / `paraview-shell`: 12 or 13 if given, else the host's
# release where it is one of those, else 13.
paraview_release() {
  case "${1:-}" in
    12 | 13) echo "$1" ;;
    *) case "$RELEASE" in 12 | 13) echo "$RELEASE" ;; *) echo 13 ;; esac ;;
  esac
}

case "${1:-}" in
  deps) deps ;;
  build) build ;;
  demo) demo ;;
  figures) build; write_figures "${2:-}" ;;
  test) run_tests ;;
  debian)
    [ $# -ge 2 ] || { echo "usage: ./dev.sh debian 12|13 [test|demo]" >&2; exit 2; }
    case "${3:-test}" in test | demo) ;; *) echo "usage: ./dev.sh debian 12|13 [test|demo]" >&2; exit 2 ;; esac
    ROOT_COMMAND=${3:-test} in_root debian "$2" ;;
  debian-shell)
    [ $# -ge 2 ] || { echo "usage: ./dev.sh debian-shell 12|13 [CMD...]" >&2; exit 2; }
    release=$2; shift 2; [ $# -gt 0 ] || set -- bash; in_root debian "$release" "$@" ;;
  paraview) in_root paraview "$(paraview_release "${2:-}")" ;;
  paraview-shell)
    shift; release=$(paraview_release "${1:-}")
    case "${1:-}" in 12 | 13) shift ;; esac
    [ $# -gt 0 ] || set -- bash; in_root paraview "$release" "$@" ;;
  _root-namespace) shift; root_namespace "$@" ;;
  _in-root-debian) in_root_debian ;;
  _in-root-paraview) in_root_paraview ;;
  *) echo "usage: ./dev.sh demo|test|figures [--readme]|build|deps|debian 12|13 [test|demo]|paraview [12|13]|debian-shell 12|13 [CMD...]|paraview-shell [12|13] [CMD...]" >&2; exit 2 ;;
esac
