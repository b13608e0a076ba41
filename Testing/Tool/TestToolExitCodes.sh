#!/usr/bin/env bash
# Usage: TestToolExitCodes.sh PARTAWARE DATA_DIR PSB_DIR
# Runs the tool on good and bad input and checks exit codes, messages and that nothing is
# written on failure.
tool=$1
data=$2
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
expect 2 "weights not summing to 1" -- "$tool" distance "$t" --source 0 --weights 0.5,0.2,0,0 --out "$tmp/a.vtp"
expect_text "Weights (0.5, 0.2, 0, 0) must each lie in \[0, 1\] and sum to 1" "weights message"
expect 2 "negative weight" -- "$tool" distance "$t" --source 0 --weights 1.5,-0.5,0,0 --out "$tmp/a.vtp"
expect 2 "three weights" -- "$tool" distance "$t" --source 0 --weights 0.5,0.5,0 --out "$tmp/a.vtp"
expect_text "four numbers" "weights count message"
expect 2 "unknown VSI weighting" -- "$tool" distance "$t" --source 0 --vsi-weighting per-edge --out "$tmp/a.vtp"
expect_text "clipped, global, median" "VSI weighting choices"
expect 2 "a removed flag" -- "$tool" distance "$t" --source 0 --alpha 1 --out "$tmp/a.vtp"
expect_text "replaced by --weights" "the removed flag names its replacement"
expect 0 "median VSI weighting" -- "$tool" distance "$t" --source 0 --vsi-weighting median --rays 5 --directions 20 --out "$tmp/m.vtp" --quiet
expect 0 "a negative coordinate and --name=value" -- "$tool" distance "$t" --source-near -1,0,0.5 --metric=geodesic --out "$tmp/n.vtp" --quiet
expect 1 "output folder missing" -- "$tool" distance "$t" --source 0 --metric geodesic --out "$tmp/nofolder/a.vtp"
expect_text "does not exist" "missing folder message"
cp "$t" "$tmp/in.off"
expect 1 "refuses to overwrite its input" -- "$tool" distance "$tmp/in.off" --source 0 --metric geodesic --out "$tmp/in.off"
cmp -s "$t" "$tmp/in.off"
ok $? "input changed"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n' >"$tmp/trunc.off"
expect 1 "truncated OFF" -- "$tool" info "$tmp/trunc.off"
expect_text "trunc.off" "error names the file"
: >"$tmp/empty.off"
expect 1 "empty file" -- "$tool" info "$tmp/empty.off"
expect 0 "geodesic distance" -- "$tool" distance "$t" --source 0,10 --metric geodesic --out "$tmp/g.vtp" --quiet
[ -s "$tmp/g.vtp" ]
ok $? "no g.vtp"
no_temporary "$tmp"
expect 0 "part-aware distance" -- "$tool" distance "$t" --source 0 --out "$tmp/p.vtp" --threads 2
expect_text "unreachable faces: 0" "part-aware distance output"
# every command's help comes from its option table: each flag with its default
for c in info distance reference-points segment evaluate render sample retrieve register; do
  expect 0 "$c --help" -- "$tool" $c --help
  expect_text "--help" "$c --help lists --help"
done
"$tool" segment --help | tr -s ' \n' '  ' >"$tmp/out"
: >"$tmp/err"
expect_text "--parts K number of parts; 0 = automatic, within \[2, --max-parts\]; default 0, range 0..256" \
  "the default and range of --parts come from the filter"
expect_text "--rays N reference-point rays per face: more lower the noise of the diameters; default 31, range 1..1000" \
  "the default and range of --rays come from the filter"

finish
