#!/usr/bin/env bash
# Usage: Testing/Reliability/run_large_mesh.sh [PSB_DIR] [MESH_ID] [LEVELS] [REPORT]
# Issue 7, item 7: a benchmark mesh Loop-subdivided to >= 1M faces (default: mesh 382, 16,152
# faces, 3 levels -> 1,033,728 faces) through the whole pipeline: `partaware info`,
# `partaware reference-points`, `partaware distance` (part-aware metric) and `partaware segment`
# (part-aware metric, K from nseg-by-model.txt). Reports wall time and peak resident memory of
# each command (/usr/bin/time -v) into REPORT (default Testing/Reliability/large_mesh.md).
#
# The subdivided mesh is written to a temporary folder (WORK to choose it; KEEP=1 to keep it),
# never into the repository. Environment: TOOL (default build-rel/bin/partaware, then
# build/bin/partaware), THREADS (default 0 = all cores), PYTHON (default /usr/bin/python3, which
# has python3-vtk9). Exit status 1 when a command fails.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
psb=${1:-$(cd "$root/.." && pwd)/shared/psb}
mesh=${2:-382}
levels=${3:-3}
report=${4:-$here/large_mesh.md}
python=${PYTHON:-/usr/bin/python3}
tool=${TOOL:-}
if [ -z "$tool" ]; then
  for t in "$root/build-rel/bin/partaware" "$root/build/bin/partaware"; do
    [ -x "$t" ] && { tool=$t; break; }
  done
fi
[ -x "$tool" ] || { echo "no partaware tool (set TOOL)" >&2; exit 2; }
[ -f "$psb/off/$mesh.off" ] || { echo "no benchmark mesh $psb/off/$mesh.off" >&2; exit 2; }
work=${WORK:-$(mktemp -d)}
mkdir -p "$work"
[ "${KEEP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT
big=$work/${mesh}_loop$levels.vtp
k=$(sed -n "${mesh}p" "$psb/nseg-by-model.txt")

# --- subdivide (vtkLoopSubdivisionFilter; the OFF read with a few lines of Python) -------------
/usr/bin/time -v -o "$work/subdivide.time" "$python" - "$psb/off/$mesh.off" "$levels" "$big" <<'EOF'
import sys
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

path, levels, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
lines = [l.split('#')[0].split() for l in open(path)]
lines = [l for l in lines if l]
assert lines[0][0] == 'OFF', 'expected an OFF header'
counts = lines[1] if len(lines[0]) == 1 else lines[0][1:]
nv, nf = int(counts[0]), int(counts[1])
start = 2 if len(lines[0]) == 1 else 1
points = vtkPoints()
points.SetDataTypeToDouble()
for l in lines[start:start + nv]:
    points.InsertNextPoint(float(l[0]), float(l[1]), float(l[2]))
polys = vtkCellArray()
for l in lines[start + nv:start + nv + nf]:
    n = int(l[0])
    polys.InsertNextCell(n)
    for i in l[1:1 + n]:
        polys.InsertCellPoint(int(i))
mesh = vtkPolyData()
mesh.SetPoints(points)
mesh.SetPolys(polys)
loop = vtkLoopSubdivisionFilter()
loop.SetInputData(mesh)
loop.SetNumberOfSubdivisions(levels)
loop.Update()
result = loop.GetOutput()
if result.GetNumberOfCells() == 0:
    sys.exit('vtkLoopSubdivisionFilter failed (non-manifold input?)')
writer = vtkXMLPolyDataWriter()
writer.SetInputData(result)
writer.SetFileName(out)
writer.SetDataModeToBinary()
writer.Write()
print(result.GetNumberOfPoints(), result.GetNumberOfCells())
EOF
[ -s "$big" ] || { echo "subdivision failed" >&2; exit 1; }

seconds() {
  sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$1" |
    awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = s * 60 + $i; printf "%.1f", s }'
}
peak_mb() {
  sed -n 's/.*Maximum resident set size (kbytes): //p' "$1" | awk '{ printf "%.0f", $1 / 1024 }'
}

rows=()
failures=0
# step NAME COMMAND...: runs and times one command
step() {
  local name=$1
  shift
  /usr/bin/time -v -o "$work/$name.time" "$@" >"$work/$name.out" 2>"$work/$name.err"
  local code=$? status=ok note=
  if [ "$code" -ne 0 ]; then
    status="FAIL (exit $code)"
    note=$(grep -m1 -v 'warning' "$work/$name.err" | cut -c1-150)
    failures=$((failures + 1))
  fi
  local w
  w=$(grep -m1 'warning:' "$work/$name.err" | sed 's/^partaware: warning: //' | cut -c1-150)
  [ -n "$w" ] && note="${note:+$note; }warning: $w"
  rows+=("| \`$name\` | $status | $(seconds "$work/$name.time") | $(peak_mb "$work/$name.time") | $note |")
  echo "$name: $status $(seconds "$work/$name.time") s $(peak_mb "$work/$name.time") MB $note"
}

threads=${THREADS:-0}
step info "$tool" info "$big"
step reference-points "$tool" reference-points "$big" --out "$work/refs.vtp" --threads "$threads" --quiet
step distance "$tool" distance "$big" --source 0 --out "$work/distance.vtp" --threads "$threads" --quiet
step segment "$tool" segment "$big" --parts "$k" --seg "$work/parts.seg" --threads "$threads" --quiet

faces=$(sed -n 's/^faces: *\([0-9]*\).*/\1/p' "$work/info.out" | head -1)
vertices=$(sed -n 's/^vertices: *\([0-9]*\).*/\1/p' "$work/info.out" | head -1)
seg_lines=$( [ -f "$work/parts.seg" ] && wc -l <"$work/parts.seg" || echo 0)
parts=$(sed -n 's/^parts: //p' "$work/segment.out")
unreachable=$(sed -n 's/^unreachable faces: //p' "$work/distance.out")
cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -1)
{
  echo "# A 1M-face mesh through the whole pipeline"
  echo
  echo "Generated by \`Testing/Reliability/run_large_mesh.sh\` on $(date -u +%Y-%m-%d), $(nproc) cores"
  echo "($cpu), $(free -g | awk '/^Mem:/ { print $2 }') GiB RAM, $(. /etc/os-release && echo "$PRETTY_NAME");"
  echo "load average at the end $(cut -d' ' -f1-3 /proc/loadavg) (other jobs were sharing the machine)."
  echo
  echo "Input: PSB mesh $mesh.off ($(awk 'NR > 1 && $0 !~ /^[ \t]*(#|$)/ { print $2; exit }' "$psb/off/$mesh.off") faces),"
  echo "$levels levels of Loop subdivision (vtkLoopSubdivisionFilter, $(seconds "$work/subdivide.time") s, $(peak_mb "$work/subdivide.time") MB in Python)"
  echo "-> **${faces:-?} faces, ${vertices:-?} vertices**, written as binary .vtp."
  echo "Each command reads the mesh itself; \`distance\` and \`segment\` each compute reference points"
  echo "and VSIs again (the part-aware metric, alpha 0.01, beta 0.195, gamma 0.795), then the"
  echo "distance from face 0 / the spectral segmentation into K = $k parts (nseg-by-model.txt line $mesh)."
  echo "Threads: $threads (0 = all cores). Peak memory is the maximum resident set size from"
  echo "\`/usr/bin/time -v\`."
  echo
  echo "| command | result | seconds | peak MB | notes |"
  echo "|---|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
  echo
  echo "Checks: the .seg has $seg_lines lines for ${faces:-?} faces; $parts parts found; distance:"
  echo "${unreachable:-?} unreachable faces."
  echo
  echo "\`partaware info\` of the subdivided mesh:"
  echo
  echo '```'
  cat "$work/info.out"
  echo '```'
} >"$report"
echo "wrote $report"
[ "$failures" -eq 0 ] && [ "$seg_lines" = "$faces" ]
