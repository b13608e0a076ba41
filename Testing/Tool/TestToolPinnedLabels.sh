#!/usr/bin/env bash
# Usage: TestToolPinnedLabels.sh PARTAWARE PSB_DIR
# Regression guards on PSB meshes, `partaware segment` with the defaults and the benchmark's k:
# - pinned labels: on five meshes, the .seg files whose SHA-256 is pinned below (byte for byte,
#   whatever the thread count, on Debian 12 and 13). A change of the segmentation's results shows
#   up here even when the RI stays the same; when it is intended, its commit says why and writes
#   the new sums (the command is the loop below);
# - agreement with the humans where the place of the cut decides the score: the rand index error
#   against all human segmentations (`partaware evaluate`) at most the bound below. Cup 24
#   (k = 2): the humans cut off the handle, a loop joined to the body at two places, which no
#   level set between the cup's two farthest ends can cut off (RI 0.38 when the split candidates
#   use those two ends only; the humans' leave-one-out RI is 0.103).
# Without the benchmark folder the checks are left out, with a note.
tool=$1
psb=${2:-}
source "$(dirname "$0")/ToolTestLib.sh"
if [ -z "$psb" ] || [ ! -f "$psb/nseg-by-model.txt" ]; then
  echo "note: benchmark folder '$psb' absent: the pinned PSB labels are not checked"
  finish
  exit $?
fi
# segment MODEL THREADS: $tmp/MODEL.seg with the benchmark's k ($k); false when the mesh is absent
segment() {
  [ -f "$psb/off/$1.off" ] || { echo "note: $psb/off/$1.off absent"; return 1; }
  k=$(sed -n "${1}p" "$psb/nseg-by-model.txt" | tr -d ' \r')
  expect 0 "segment PSB $1, k $k, $2 threads" -- "$tool" segment \
    "$psb/off/$1.off" --parts "$k" --threads "$2" --seg "$tmp/$1.seg" --quiet
}
# model, SHA-256 of the .seg
while read -r model sum; do
  for threads in 1 2; do
    segment "$model" $threads || continue
    got=$(sha256sum <"$tmp/$model.seg" | cut -c1-64)
    [ "$got" = "$sum" ]
    ok $? "PSB $model ($threads threads): .seg SHA-256 $got, pinned $sum"
  done
done <<'PINNED'
1 145dfce19145bf42d87590aaeb0978ed0efd3544265f6b9eef9e9a981ac3520e
25 2e830179e7caca770d3a0d22640afc4b0fd2b35f3cac2935c5f33e8983cb20f8
101 d1bcfe9b0559034adcf283cc5ec4feddd62e29be74154552c57b3e290ed73399
231 9bf7d8fa594b2e205caa5c9aae3e7caf47fee70aee111ede25a586a8fdb1fc2b
347 d7446dcae7c29debb175ef5bee26da340d99cca1e39d740b1a28d111f0dbd3c9
PINNED
# model, the largest rand index error allowed
while read -r model bound; do
  segment "$model" 2 || continue
  parts=$(sort -u "$tmp/$model.seg" | wc -l)
  [ "$parts" -eq "$k" ]
  ok $? "PSB $model: $parts parts, k $k"
  expect 0 "evaluate PSB $model" -- "$tool" evaluate "$psb/off/$model.off" "$tmp/$model.seg" \
    "$psb"/seg/"$model"/*.seg
  ri=$(sed -n 's/^rand index error: \([0-9.e+-]*\).*/\1/p' "$tmp/out" | head -n 1)
  awk -v r="$ri" -v b="$bound" 'BEGIN { exit !(r != "" && r <= b) }'
  ok $? "PSB $model: rand index error $ri, at most $bound"
done <<'BOUNDS'
24 0.10
BOUNDS
finish
