#!/usr/bin/env bash
# Usage: TestToolExitCodes.sh PARTAWARE DATA_DIR PSB_DIR
# Runs the tool on good and bad input and checks exit codes, messages and that nothing is
# written on failure.
set -u
tool=$1
data=$2
psb=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0

# expect, expect_text, expect_absent
source "$(dirname "$0")/ToolTestLib.sh"

t="$data/t_shape.off"
expect 0 "help" -- "$tool" --help
expect_text "Commands:" "help lists the commands"
expect 2 "no command" -- "$tool"
expect 2 "unknown command" -- "$tool" frobnicate
expect_text "unknown command" "unknown command message"
expect 0 "info" -- "$tool" info "$t"
expect_text "connected components:   1" "info counts components"
expect 1 "info of a missing file" -- "$tool" info "$tmp/none.off"
expect_text "no such file" "missing file message"
expect 2 "unknown option" -- "$tool" distance "$t" --source 0 --out "$tmp/a.vtp" --frob
expect_text "unknown option --frob" "unknown option message"
expect 2 "source not a number" -- "$tool" distance "$t" --source abc --out "$tmp/a.vtp"
expect 1 "source out of range" -- "$tool" distance "$t" --source 99999999 --metric geodesic --out "$tmp/a.vtp"
expect_text "outside" "bad source message"
expect_absent "$tmp/a.vtp" "no output after a failure"
expect 2 "weights not summing to 1" -- "$tool" distance "$t" --source 0 --alpha 0.5 --beta 0.2 --out "$tmp/a.vtp"
expect_text "sum to 1" "weights message"
expect 2 "negative weight" -- "$tool" distance "$t" --source 0 --alpha 1.5 --beta -0.5 --out "$tmp/a.vtp"
expect 2 "median passes out of range" -- "$tool" distance "$t" --source 0 --vsi-median 6 --out "$tmp/a.vtp"
expect_text "vsi-median" "median range message"
expect 2 "clip slope out of range" -- "$tool" distance "$t" --source 0 --vsi-clip-slope 1.5 --out "$tmp/a.vtp"
expect_text "vsi-clip-slope" "clip slope range message"
expect 0 "median filter and clip slope accepted" -- "$tool" distance "$t" --source 0 --vsi-median 1 --vsi-clip-slope 0.2 --rays 5 --directions 20 --out "$tmp/m.vtp" --quiet
expect 1 "output folder missing" -- "$tool" distance "$t" --source 0 --metric geodesic --out "$tmp/nofolder/a.vtp"
expect_text "does not exist" "missing folder message"
cp "$t" "$tmp/in.off"
expect 1 "refuses to overwrite its input" -- "$tool" distance "$tmp/in.off" --source 0 --metric geodesic --out "$tmp/in.off"
cmp -s "$t" "$tmp/in.off" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: input changed"; }
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n' >"$tmp/trunc.off"
expect 1 "truncated OFF" -- "$tool" info "$tmp/trunc.off"
expect_text "trunc.off" "error names the file"
: >"$tmp/empty.off"
expect 1 "empty file" -- "$tool" info "$tmp/empty.off"
expect 0 "geodesic distance" -- "$tool" distance "$t" --source 0,10 --metric geodesic --out "$tmp/g.vtp" --quiet
[ -s "$tmp/g.vtp" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: no g.vtp"; }
ls "$tmp" | grep -q partaware-tmp && { fail=$((fail + 1)); echo "FAIL: temporary file left"; } || pass=$((pass + 1))
expect 0 "part-aware distance" -- "$tool" distance "$t" --source 0 --out "$tmp/p.vtp" --threads 2
expect_text "unreachable faces: 0" "part-aware distance output"
for c in info distance reference-points segment evaluate render; do
  expect 0 "$c --help" -- "$tool" $c --help
done

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
