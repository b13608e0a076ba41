#!/usr/bin/env bash
# Usage: run_readme_quickstart.sh BUILD_DIR SOURCE_DIR
# Runs the README's quick start as a user would, so that the README cannot drift from the code.
# Every fenced block of README.md preceded by a line `<!-- quickstart: FILE -->` is written to
# FILE in a scratch folder outside the checkout (the CMake project, the C++ and Python programs,
# the shell commands, the expected output). The shell blocks then run there, with HOME set to a
# temporary folder (the README installs into $HOME/partaware), `build` and `Data` linking to the
# build tree and the checkout's Data. Checks: the C++ and the Python program print the same
# line, with the number of parts and a largest distance that agree with the README's expected
# output (parts exactly, the distance within 10 %, finite and positive); each .vtp holds PartId
# and PartAwareDistance on every face, and its PartId equals, face for face, the labels that
# `partaware segment --parts K` writes for the same mesh.
set -euo pipefail
build=$(realpath "$1")
src=$(realpath "$2")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() {
  echo "readme quickstart: $*" >&2
  exit 1
}

work=$tmp/work
mkdir -p "$work" "$tmp/home"
/usr/bin/python3 - "$src/README.md" "$work" <<'EOF'
import os, re, sys
readme, work = sys.argv[1], sys.argv[2]
lines = open(readme, encoding="utf-8").read().split("\n")
written = []
i = 0
while i < len(lines):
    m = re.fullmatch(r"<!-- quickstart: (\S+) -->", lines[i].strip())
    i += 1
    if not m:
        continue
    name = m.group(1)
    if i >= len(lines) or not lines[i].startswith("```"):
        sys.exit(f"README.md:{i}: the marker of {name} is not followed by a fenced block")
    end = i + 1
    while end < len(lines) and lines[end] != "```":
        end += 1
    if end == len(lines):
        sys.exit(f"README.md:{i + 1}: the block of {name} is not closed")
    path = os.path.join(work, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines[i + 1:end]) + "\n")
    written.append(name)
    i = end + 1
wanted = ["quickstart/CMakeLists.txt", "quickstart/quickstart.cxx", "run-cxx.sh",
          "quickstart.py", "run-python.sh", "expected-output.txt"]
missing = [w for w in wanted if w not in written]
if missing:
    sys.exit("README.md has no quick-start block for " + ", ".join(missing))
print("readme quickstart: extracted", ", ".join(written))
EOF

ln -s "$build" "$work/build"
ln -s "$src/Data" "$work/Data"
run() { # run a README shell block in the scratch folder
  (cd "$work" && env HOME="$tmp/home" bash -euo pipefail "$1")
}

# The C++ block: install, configure and build the downstream project, run it.
run run-cxx.sh >"$tmp/cxx.log" 2>&1 || { cat "$tmp/cxx.log" >&2; fail "run-cxx.sh failed"; }
cxx=$(grep '^parts: ' "$tmp/cxx.log" || true)
[ -n "$cxx" ] || { cat "$tmp/cxx.log" >&2; fail "the C++ program printed no 'parts:' line"; }
mv "$work/t_shape_parts.vtp" "$work/cxx.vtp"

# The README installs the Python package into lib/python3/dist-packages, where Debian's VTK puts
# it; a build against another VTK (ParaView's) installs it elsewhere: link that folder there.
prefix=$tmp/home/partaware
init=$(find "$prefix" -path '*/partaware/__init__.py' -not -path '*/batch/*' | head -n 1)
[ -n "$init" ] || fail "no Python package partaware under the install prefix"
python_dir=$(dirname "$(dirname "$init")")
debian_dir=$prefix/lib/python3/dist-packages
if [ ! -e "$debian_dir" ]; then
  echo "readme quickstart: the Python package is in $python_dir (not Debian's layout); linked"
  mkdir -p "$(dirname "$debian_dir")"
  ln -s "$python_dir" "$debian_dir"
fi

run run-python.sh >"$tmp/python.log" 2>&1 || { cat "$tmp/python.log" >&2; fail "run-python.sh failed"; }
py=$(grep '^parts: ' "$tmp/python.log" || true)
[ -n "$py" ] || { cat "$tmp/python.log" >&2; fail "the Python program printed no 'parts:' line"; }
mv "$work/t_shape_parts.vtp" "$work/python.vtp"

echo "C++:      $cxx"
echo "Python:   $py"
echo "expected: $(cat "$work/expected-output.txt")"
[ "$cxx" = "$py" ] || fail "the C++ and the Python quick start disagree"

# Parts and distance against the README's expected output; the .vtp files against the tool.
parts=$(sed -n 's/^parts: \([0-9]*\),.*/\1/p' <<<"$cxx")
"$build/bin/partaware" segment "$src/Data/t_shape.off" --parts "$parts" --seg "$tmp/tool.seg" \
  --quiet >/dev/null
PYTHONPATH=$python_dir /usr/bin/python3 - "$cxx" "$work/expected-output.txt" "$tmp/tool.seg" \
  "$work/cxx.vtp" "$work/python.vtp" <<'EOF'
import math, re, sys
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
line, expected_file, seg, *vtps = sys.argv[1:]
pattern = r"parts: (\d+), largest distance from face 0: (\S+)"
got = re.fullmatch(pattern, line)
want = re.fullmatch(pattern, open(expected_file).read().strip())
if not got or not want:
    sys.exit(f"readme quickstart: unexpected output {line!r} or README expectation")
parts, distance = int(got.group(1)), float(got.group(2))
if parts != int(want.group(1)):
    sys.exit(f"readme quickstart: {parts} parts, the README says {want.group(1)}")
if not (math.isfinite(distance) and distance > 0):
    sys.exit(f"readme quickstart: the largest distance {distance} is not finite and positive")
if abs(distance / float(want.group(2)) - 1) > 0.1:
    sys.exit(f"readme quickstart: largest distance {distance}, the README says {want.group(2)}")
labels = [int(s) for s in open(seg).read().split()]
for vtp in vtps:
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(vtp)
    reader.Update()
    mesh = reader.GetOutput()
    ids, dist = (mesh.GetCellData().GetArray(n) for n in ("PartId", "PartAwareDistance"))
    if ids is None or dist is None:
        sys.exit(f"readme quickstart: {vtp} lacks PartId or PartAwareDistance")
    n = mesh.GetNumberOfCells()
    if n != len(labels) or ids.GetNumberOfTuples() != n or dist.GetNumberOfTuples() != n:
        sys.exit(f"readme quickstart: {vtp}: {n} faces, arrays of another size, or not the tool's")
    if [int(ids.GetValue(i)) for i in range(n)] != labels:
        sys.exit(f"readme quickstart: {vtp}: PartId differs from `partaware segment --parts {parts}`")
    if not all(math.isfinite(dist.GetValue(i)) for i in range(n)):
        sys.exit(f"readme quickstart: {vtp}: a distance is not finite")
print(f"readme quickstart: ok ({parts} parts, {n} faces, labels equal to the tool's)")
EOF
