#!/usr/bin/env bash
# Runs the benchmark programs and writes docs/results-<what>.md with the machine
# noted; segmentation writes BUILD_DIR/results-segmentation.md instead, because
# docs/results-segmentation.md gathers the tables of several programs, each with its command.
# Usage:
#   Testing/Benchmark/run_benchmarks.sh [BUILD_DIR] [metric|segmentation|sampling|retrieval|all]
# (a build with ./dev.sh build first). Benchmarks are not tests: they print tables, nothing fails.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
what=${2:-all}
psb=${PARTAWARE_PSB_DIR:-$(cd .. && pwd)/shared/psb}
export PARTAWARE_PSB_DIR=$psb
machine() {
  echo "Machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(free -g | awk '/Mem:/{print $2}') GiB;"
  echo "Debian $(cat /etc/debian_version), g++ $(g++ -dumpversion), run $(date -u '+%Y-%m-%d %H:%M UTC'),"
  echo "load average before the run: $(cut -d' ' -f1-3 /proc/loadavg)."
}
if [ "$what" = metric ] || [ "$what" = all ]; then
  out=docs/results-metric.md
  {
    echo "# Ray casting, reference points and VSIs"
    echo
    machine
    echo
    echo "## Ray casting backends (BenchRayCasting --quick)"
    echo
    "$build/bin/BenchRayCasting" --quick "$psb/off/1.off" "$psb/off/281.off" "$psb/off/284.off" Data/t_shape.off
    echo
    echo "## Reference points + VSIs (BenchMetric, 2 threads)"
    echo
    "$build/bin/BenchMetric" --threads 2 --subset 0.005 Data/t_shape.off "$psb/off/1.off" "$psb/off/281.off" "$psb/off/284.off"
    echo
    if [ -x "$build/bin/BenchShapeDiameter" ]; then
      echo "## Shape diameter: PartAware against CGAL 5.5 sdf_values (BenchShapeDiameter)"
      echo
      "$build/bin/BenchShapeDiameter" Data/t_shape.off "$psb/off/1.off" "$psb/off/281.off" "$psb/off/284.off"
    fi
  } > "$out" 2>&1
  echo "wrote $out"
fi
if [ "$what" = segmentation ] || [ "$what" = all ]; then
  out=$build/results-segmentation.md
  {
    echo "# Segmentation on the Princeton Segmentation Benchmark subset (76 meshes)"
    echo
    machine
    echo
    echo "Every mesh segmented with k from nseg-by-model.txt, scored against all of its human"
    echo "segmentations (partaware evaluate's metrics), averaged per model, then over models."
    echo "s/mesh: segmentation time, plus the reference points and VSIs for the part-aware metric."
    "$build/bin/BenchSegmentation" "$psb" --split ${BENCH_CONFIGS:+--configs "$BENCH_CONFIGS"}
  } > "$out" 2>/dev/null
  echo "wrote $out"
fi
if [ "$what" = sampling ] || [ "$what" = all ]; then
  out=docs/results-sampling.md
  {
    echo "# Part-aware against geodesic max-min sampling near part boundaries (paper §5.3)"
    echo
    machine
    echo
    echo "BenchSampling: for the T shape (parts: post below z = 2, bar above) and six PSB meshes"
    echo "(parts: the first human segmentation, seg/N/N_0.seg), the band is the faces within a"
    echo "dual-graph geodesic distance of 2, 3 or 5 % of the bounding-box diagonal from a cut (a dual"
    echo "edge between faces of different labels). Concentration = (samples in the band / samples) /"
    echo "(band area / total area): 1 when samples are spread by area. Both samplings take 10 % of"
    echo "the faces; part-aware = the sampling preset (alpha 0.01, gamma 0.99, default reference"
    echo "points and VSIs), geodesic = alpha 1. 'PA s': the part-aware sampling alone (metric"
    echo "excluded), one thread. Tessellation: vtkPartAwareSampleTessellation's triangles over the"
    echo "part-aware samples (skipped vertices = holes)."
    echo
    echo "## Default metric (VSI difference weighted 'clipped')"
    echo
    OMP_NUM_THREADS=2 "$build/bin/BenchSampling" Data/t_shape.off "$psb"
    for fit in global none per-edge; do
      echo
      echo "## The same with the VSI difference weighted '$fit' (--vsi-fit $fit; default above: clipped)"
      echo
      OMP_NUM_THREADS=2 "$build/bin/BenchSampling" Data/t_shape.off "$psb" --vsi-fit "$fit"
    done
  } > "$out" 2>/dev/null
  echo "wrote $out"
fi
if [ "$what" = retrieval ] || [ "$what" = all ]; then
  out=docs/results-retrieval.md
  start=$(date +%s)
  {
    echo "# Shape retrieval by shape distributions on the PSB subset (76 meshes, paper §5.4)"
    echo
    machine
    echo
    echo "BenchRetrieval (2 threads): the descriptors of vtkPartAwareShapeDistribution /"
    echo "\`partaware retrieve\` with their defaults, leave-one-out over the 19 categories."
    echo
    "$build/bin/BenchRetrieval" "$psb" --threads 2 --seeds 1,2
    echo
    echo "Wall time of the whole run: $(( $(date +%s) - start )) s; load average after: $(cut -d' ' -f1-3 /proc/loadavg)."
  } > "$out" 2>/dev/null
  echo "wrote $out"
fi
