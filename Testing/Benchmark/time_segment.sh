#!/usr/bin/env bash
# Wall time of the whole `partaware segment` command (read, reference points, VSIs, metric,
# spectral segmentation, write) on the benchmark meshes of 15K-25K faces, with k from
# nseg-by-model.txt (or, with "auto", the automatic k), two threads. Prints a markdown table
# with the machine and its load.
# Usage: Testing/Benchmark/time_segment.sh [BUILD_DIR] [MIN_FACES] [MAX_FACES] [auto]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
lo=${2:-15000}
hi=${3:-25000}
auto=${4:-}
[ -z "$auto" ] || [ "$auto" = auto ] || { echo "time_segment.sh: the fourth argument is \"auto\" or nothing" >&2; exit 2; }
psb=${PARTAWARE_PSB_DIR:-$(cd .. && pwd)/shared/psb}
[ -d "$psb/off" ] || { echo "time_segment.sh: no benchmark meshes in $psb/off" >&2; exit 1; }
tool=$build/bin/partaware
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "Machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'); run $(date -u '+%Y-%m-%d %H:%M UTC');"
echo "load average before the run: $(cut -d' ' -f1-3 /proc/loadavg). \`partaware segment MESH$([ -n "$auto" ] && echo "\` (automatic k)" || echo " --parts K\`"), defaults, OMP_NUM_THREADS=2."
echo
echo "| mesh | faces | k | wall s | CPU s | peak MB |"
echo "|---|---|---|---|---|---|"
total=0; n=0
for f in $(ls "$psb/off" | sort -n); do
  id=${f%.off}
  faces=$(awk 'NR==2{print $2; exit}' "$psb/off/$f")
  [ "$faces" -ge "$lo" ] && [ "$faces" -le "$hi" ] || continue
  k=$(sed -n "${id}p" "$psb/nseg-by-model.txt")
  parts=(--parts "$k")
  [ -z "$auto" ] || parts=()
  OMP_NUM_THREADS=2 /usr/bin/time -f "%e %U %S %M" -o "$tmp/t" "$tool" segment "$psb/off/$f" \
    "${parts[@]}" --seg "$tmp/$id.seg" --quiet >/dev/null 2>&1
  [ -z "$auto" ] || k="auto $(sort -un "$tmp/$id.seg" | wc -l)"
  read -r wall user sys rss <"$tmp/t"
  printf "| %s | %s | %s | %.2f | %.2f | %d |\n" "$id" "$faces" "$k" "$wall" "$(awk -v a="$user" -v b="$sys" 'BEGIN{print a+b}')" $((rss / 1024))
  total=$(awk -v a="$total" -v b="$wall" 'BEGIN{print a+b}'); n=$((n + 1))
done
[ "$n" -gt 0 ] && printf "\nmean wall time over %d meshes: %.2f s; load average after: %s\n" "$n" "$(awk -v a="$total" -v b="$n" 'BEGIN{print a/b}')" "$(cut -d' ' -f1-3 /proc/loadavg)"
