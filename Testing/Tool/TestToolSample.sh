#!/usr/bin/env bash
# Usage: TestToolSample.sh PARTAWARE DATA_DIR
# partaware sample: usage errors (exit 2), failures (exit 1, a message, nothing written), and
# good runs (the counts, the outputs, determinism, the picture when an X display is there).
set -u
tool=$1
data=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
t="$data/t_shape.off"

# want CODE PATTERN DESCRIPTION -- COMMAND...: exit CODE and PATTERN (grep -E; "" = any) in the
# output
want() {
  local code=$1 pattern=$2 what=$3
  shift 4
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -ne "$code" ]; then
    fail=$((fail + 1)); echo "FAIL: $what: exit $got, expected $code"; head -5 "$tmp/err"
  elif [ -n "$pattern" ] && ! grep -qE -- "$pattern" "$tmp/out" "$tmp/err"; then
    fail=$((fail + 1)); echo "FAIL: $what: no '$pattern' in the output"; head -5 "$tmp/err"
  else
    pass=$((pass + 1))
  fi
}
# has PATTERN DESCRIPTION: the last command's output contains PATTERN (grep -E)
has() {
  if grep -qE -- "$1" "$tmp/out" "$tmp/err"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $2: no '$1'"; fi
}
# absent FILE DESCRIPTION
absent() {
  if [ -e "$1" ]; then fail=$((fail + 1)); echo "FAIL: $2: $1 was written"; else pass=$((pass + 1)); fi
}

o="$tmp/s.vtp"
want 0 "--tessellation" "help" -- "$tool" sample --help
want 0 "sample MESH" "listed in the main help" -- "$tool" --help
want 2 "exactly one MESH" "no mesh" -- "$tool" sample --out "$o"
want 2 "--out is required" "no --out" -- "$tool" sample "$t" --count 10
want 2 "either --count or --rate" "count and rate" -- "$tool" sample "$t" --count 10 --rate 0.1 --out "$o"
want 2 "whole number" "count not a number" -- "$tool" sample "$t" --count ten --out "$o"
want 2 "outside" "count 0" -- "$tool" sample "$t" --count 0 --out "$o"
want 2 "outside" "rate 0" -- "$tool" sample "$t" --rate 0 --out "$o"
want 2 "outside" "rate above 1" -- "$tool" sample "$t" --rate 1.5 --out "$o"
want 2 "outside" "negative first sample" -- "$tool" sample "$t" --first -3 --out "$o"
want 2 "needs --png" "compare without a picture" -- "$tool" sample "$t" --compare-geodesic --out "$o"
want 2 "\.png" "picture not a .png" -- "$tool" sample "$t" --png "$tmp/p.jpg" --out "$o"
want 2 "unknown option --frob" "unknown option" -- "$tool" sample "$t" --frob --out "$o"
want 2 "sum to 1" "bad weights" -- "$tool" sample "$t" --alpha 0.5 --out "$o"
want 2 "metric" "unknown metric" -- "$tool" sample "$t" --metric nonsense --out "$o"
absent "$o" "no output after usage errors"
want 1 "cannot take 5000 samples of 4400 faces" "more samples than faces" -- \
  "$tool" sample "$t" --metric geodesic --count 5000 --out "$o" --tessellation "$tmp/t.vtp"
absent "$o" "no output after too many samples"
absent "$tmp/t.vtp" "no tessellation after too many samples"
want 1 "outside \[0, 4400\)" "first sample out of range" -- "$tool" sample "$t" --metric geodesic --first 4400 --out "$o"
absent "$o" "no output after a bad first sample"
want 1 "does not exist" "missing output folder" -- "$tool" sample "$t" --metric geodesic --out "$tmp/none/s.vtp"
printf 'OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n' >"$tmp/nan.off"
want 1 "not finite" "NaN coordinates" -- "$tool" sample "$tmp/nan.off" --metric geodesic --out "$o"
absent "$o" "no output after NaN input"
printf 'OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n3 0 1 2\n3 3 4 5\n' >"$tmp/two.off"
want 1 "connected components" "one sample for two components" -- "$tool" sample "$tmp/two.off" --metric geodesic --count 1 --out "$o"
want 0 "components: 2" "two samples for two components" -- "$tool" sample "$tmp/two.off" --metric geodesic --count 2 --out "$o"
rm -f "$o"
want 1 "no such file" "missing mesh" -- "$tool" sample "$tmp/none.off" --out "$o"

want 0 "samples: 50" "geodesic sampling" -- "$tool" sample "$t" --metric geodesic --count 50 --first 7 \
  --out "$o" --samples "$tmp/pts.vtp" --tessellation "$tmp/t.vtp" --quiet
has "first sample: 7" "first sample honoured"
has "tessellation: 50 vertices" "tessellation over the samples"
for f in "$o" "$tmp/pts.vtp" "$tmp/t.vtp"; do
  [ -s "$f" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: $f not written"; }
done
for a in PartAwareSample PartAwareSampleRegion PartAwareSampleDistance; do
  want 0 "" "array $a in the output" -- grep -q "Name=\"$a\"" "$o"
done
want 0 "samples: 220" "part-aware sampling, 5 %" -- "$tool" sample "$t" --rate 0.05 --threads 2 --out "$o"
has "metric: sampling \(alpha 0.01 beta 0 gamma 0.99" "the sampling preset by default"
grep -v wrote "$tmp/out" >"$tmp/first"
want 0 "samples: 220" "part-aware sampling, 1 thread" -- "$tool" sample "$t" --rate 0.05 --threads 1 --out "$o" --quiet
grep -v wrote "$tmp/out" >"$tmp/second"
cmp -s "$tmp/first" "$tmp/second" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: 1 and 2 threads differ"; diff "$tmp/first" "$tmp/second"; }
if [ -n "${DISPLAY:-}" ]; then
  want 0 "wrote: .*p.png" "side-by-side picture" -- "$tool" sample "$t" --rate 0.05 --out "$o" \
    --png "$tmp/p.png" --compare-geodesic --size 200x200 --up z --quiet
  [ -s "$tmp/p.png" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: no picture"; }
else
  echo "no X display: picture not checked"
fi
ls "$tmp" | grep -q partaware-tmp && { fail=$((fail + 1)); echo "FAIL: temporary file left"; } || pass=$((pass + 1))

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
