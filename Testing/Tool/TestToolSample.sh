#!/usr/bin/env bash
# Usage: TestToolSample.sh PARTAWARE DATA_DIR
# partaware sample: usage errors (exit 2), failures (exit 1, a message, nothing written), and
# good runs (the counts, the outputs, determinism, the picture when an X display is there).
tool=$1
data=$2
source "$(dirname "$0")/ToolTestLib.sh"
t="$data/t_shape.off"
has() { says "$@"; } # has PATTERN DESCRIPTION: the last command's output contains PATTERN
absent() { expect_absent "$@"; } # absent FILE DESCRIPTION

o="$tmp/s.vtp"
want 0 "--tessellation" "help" -- "$tool" sample --help
want 0 "sample MESH" "listed in the main help" -- "$tool" --help
want 2 "exactly one MESH" "no mesh" -- "$tool" sample --out "$o"
want 2 "--out is required" "no --out" -- "$tool" sample "$t" --count 10
want 2 "either --count or --rate" "count and rate" -- "$tool" sample "$t" --count 10 --rate 0.1 --out "$o"
want 2 "whole number" "count not a number" -- "$tool" sample "$t" --count ten --out "$o"
want 2 "outside" "negative count" -- "$tool" sample "$t" --count -1 --out "$o"
want 2 "outside" "rate 0" -- "$tool" sample "$t" --rate 0 --out "$o"
want 2 "outside" "rate above 1" -- "$tool" sample "$t" --rate 1.5 --out "$o"
want 2 "\.png" "picture not a .png" -- "$tool" sample "$t" --png "$tmp/p.jpg" --out "$o"
want 2 "unknown option --frob" "unknown option" -- "$tool" sample "$t" --frob --out "$o"
want 2 "sum to 1" "bad weights" -- "$tool" sample "$t" --weights 0.5,0,0,0 --out "$o"
want 2 "replaced by --points" "the old samples flag" -- "$tool" sample "$t" --samples "$tmp/x.vtp" --out "$o"
want 2 "metric" "unknown metric" -- "$tool" sample "$t" --metric nonsense --out "$o"
absent "$o" "no output after usage errors"
want 1 "cannot take 5000 samples of 4400 faces" "more samples than faces" -- \
  "$tool" sample "$t" --metric geodesic --count 5000 --out "$o" --tessellation "$tmp/t.vtp"
absent "$o" "no output after too many samples"
absent "$tmp/t.vtp" "no tessellation after too many samples"
want 1 "does not exist" "missing output folder" -- "$tool" sample "$t" --metric geodesic --out "$tmp/none/s.vtp"
printf 'OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n' >"$tmp/nan.off"
want 1 "not finite" "NaN coordinates" -- "$tool" sample "$tmp/nan.off" --metric geodesic --out "$o"
absent "$o" "no output after NaN input"
printf 'OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n3 0 1 2\n3 3 4 5\n' >"$tmp/two.off"
want 1 "connected components" "one sample for two components" -- "$tool" sample "$tmp/two.off" --metric geodesic --count 1 --out "$o"
want 0 "components: 2" "two samples for two components" -- "$tool" sample "$tmp/two.off" --metric geodesic --count 2 --out "$o"
rm -f "$o"
want 1 "no such file" "missing mesh" -- "$tool" sample "$tmp/none.off" --out "$o"

want 0 "samples: 50" "geodesic sampling" -- "$tool" sample "$t" --metric geodesic --count 50 \
  --out "$o" --points "$tmp/pts.vtp" --tessellation "$tmp/t.vtp" --quiet
has "first sample: [0-9]+" "first sample printed"
has "tessellation: 50 vertices" "tessellation over the samples"
for f in "$o" "$tmp/pts.vtp" "$tmp/t.vtp"; do
  [ -s "$f" ]
  ok $? "$f not written"
done
for a in PartAwareSample PartAwareSampleRegion PartAwareSampleDistance; do
  want 0 "" "array $a in the output" -- grep -q "Name=\"$a\"" "$o"
done
want 0 "samples: 220" "part-aware sampling, 5 %" -- "$tool" sample "$t" --rate 0.05 --threads 2 --out "$o"
has "metric: sampling \(alpha 0.01 beta 0 gamma 0.99" "the sampling preset by default"
grep -v wrote "$tmp/out" >"$tmp/first"
want 0 "samples: 220" "part-aware sampling, 1 thread" -- "$tool" sample "$t" --rate 0.05 --threads 1 --out "$o" --quiet
grep -v wrote "$tmp/out" >"$tmp/second"
diff "$tmp/first" "$tmp/second" >"$tmp/err"
ok $? "1 and 2 threads differ"
if [ -n "${DISPLAY:-}" ]; then
  want 0 "wrote: .*p.png" "picture" -- "$tool" sample "$t" --rate 0.05 --out "$o" \
    --png "$tmp/p.png" --size 200x200 --up z --quiet
  [ -s "$tmp/p.png" ]
  ok $? "no picture"
else
  echo "no X display: picture not checked"
fi
no_temporary "$tmp"
finish
