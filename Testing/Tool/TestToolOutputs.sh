#!/usr/bin/env bash
# Usage: TestToolOutputs.sh PARTAWARE DATA_DIR
# How the tool writes its outputs: every mesh format by extension (.ply included), symbolic
# links written through, FIFOs, devices and "-" streamed (never replaced by a regular file),
# one command's outputs committed together or not at all (a bad second output, a write past
# the file-size limit, SIGTERM while writing), no temporary file left behind, and no crash
# when a .vtp cannot be written.
tool=$1
data=$2
source "$(dirname "$0")/ToolTestLib.sh"
check() { ok "$@"; }

in=$tmp/in
out=$tmp/written
mkdir -p "$in" "$out"
octa_v='1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n'
octa_f='3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n'
printf "OFF\n6 8 0\n${octa_v}${octa_f}" >"$in/octa.off"
snake=$data/snake.off
faces() { sed -n 's/^faces: *//p' "$tmp/out" | head -1; }

# --- every mesh format out, and read back with the same faces --------------------------------
for ext in vtp vtk ply stl obj off; do
  expect 0 "distance --out .$ext" -- "$tool" distance "$in/octa.off" --source 0 --metric geodesic \
    --out "$out/d.$ext" --quiet
  [ -s "$out/d.$ext" ]
  check $? "distance wrote d.$ext"
  expect 0 "info d.$ext" -- "$tool" info "$out/d.$ext"
  says "^faces: +8( |$)" "d.$ext read back with its 8 faces"
  expect 0 "segment --out .$ext" -- "$tool" segment "$in/octa.off" --parts 2 --metric geodesic \
    --out "$out/s.$ext" --quiet
  [ -s "$out/s.$ext" ]
  check $? "segment wrote s.$ext"
done
expect 0 "reference-points --out .ply --points .ply" -- "$tool" reference-points "$in/octa.off" \
  --out "$out/r.ply" --points "$out/rp.ply" --quiet
[ -s "$out/r.ply" ] && [ -s "$out/rp.ply" ]
check $? "reference-points wrote both .ply files"
says "wrote: $out/rp.ply" "reference-points reports the points file"
no_temporary "$out"
! ls "$out" | grep -q 'partaware-tmp'
check $? "no VTK-renamed temporary (X.ply.partaware-tmp.ply) left"

# --- symbolic links are written through; the link stays a link --------------------------------
printf 'old\n' >"$out/target.seg"
ln -s target.seg "$out/link.seg"
ln -s "$out/created.vtp" "$out/dangling.vtp"
expect 0 "segment through links" -- "$tool" segment "$in/octa.off" --parts 2 --metric geodesic \
  --seg "$out/link.seg" --out "$out/dangling.vtp" --quiet
[ -L "$out/link.seg" ] && [ -L "$out/dangling.vtp" ]
check $? "the symbolic links are still links"
[ "$(wc -l <"$out/target.seg")" -eq 8 ] && [ -s "$out/created.vtp" ]
check $? "the links' targets hold the new outputs"
no_temporary "$out"
# a link to a device: written to, neither the link nor the device replaced
ln -s /dev/null "$out/null.seg"
expect 0 "segment --seg into a link to /dev/null" -- "$tool" segment "$in/octa.off" --parts 2 \
  --metric geodesic --seg "$out/null.seg" --quiet
[ -L "$out/null.seg" ] && [ -c /dev/null ]
check $? "a link to /dev/null stays a link to a character device"

# --- FIFOs, devices and standard output get the bytes streamed --------------------------------
mkfifo "$out/labels.seg"
timeout 60 cat "$out/labels.seg" >"$tmp/from_fifo" &
reader=$!
expect 0 "segment --seg into a FIFO" -- "$tool" segment "$in/octa.off" --parts 2 --metric geodesic \
  --seg "$out/labels.seg" --quiet
wait $reader
[ -p "$out/labels.seg" ]
check $? "the FIFO is still a FIFO"
[ "$(wc -l <"$tmp/from_fifo")" -eq 8 ]
check $? "the FIFO's reader got the 8 labels"
expect 0 "segment --seg -" -- "$tool" segment "$in/octa.off" --parts 2 --metric geodesic --seg - --quiet
[ "$(grep -c '^[0-9][0-9]*$' "$tmp/out")" -eq 8 ] && ! grep -q "faces:" "$tmp/out"
check $? "--seg - writes the labels alone on standard output"
says "faces: 8" "with --seg -, the report goes to standard error"
expect 0 "segment --seg /dev/stdout" -- "$tool" segment "$in/octa.off" --parts 2 --metric geodesic \
  --seg /dev/stdout --quiet
[ "$(grep -c '^[0-9][0-9]*$' "$tmp/out")" -eq 8 ]
check $? "--seg /dev/stdout writes the labels to standard output"
expect 1 "--out - (a mesh has no format on a stream)" -- "$tool" segment "$in/octa.off" --parts 2 --out - --quiet
says "standard output" "--out - message"
block=$(find /dev -maxdepth 1 -type b 2>/dev/null | head -1)
if [ -n "$block" ]; then
  expect 1 "a block device is refused" -- "$tool" segment "$in/octa.off" --parts 2 --seg "$block" --quiet
  says "block device" "block device message"
  [ -b "$block" ]
  check $? "$block is still a block device"
fi
[ -c /dev/null ]
check $? "/dev/null is still a character device"

# --- outputs commit together: a bad output fails before any work, nothing is replaced --------
printf 'old seg\n' >"$out/keep.seg"
cp "$out/keep.seg" "$tmp/keep.before"
expect 1 "segment --seg good --out bad extension" -- "$tool" segment "$in/octa.off" --parts 2 \
  --seg "$out/keep.seg" --out "$out/keep.xyz" --quiet
says "unknown output format" "bad extension message"
! grep -q "^parts:" "$tmp/out"
check $? "the bad output is found before the computation"
cmp -s "$out/keep.seg" "$tmp/keep.before"
check $? "the .seg is unchanged when --out is bad"
expect 1 "segment --seg good --out into a missing folder" -- "$tool" segment "$in/octa.off" --parts 2 \
  --seg "$out/keep.seg" --out "$out/none/keep.vtp" --quiet
cmp -s "$out/keep.seg" "$tmp/keep.before"
check $? "the .seg is unchanged when --out's folder is missing"
expect 1 "the same file twice" -- "$tool" segment "$in/octa.off" --parts 2 --seg "$out/twice.vtp" \
  --out "$out/twice.vtp" --quiet
expect 1 "the same file twice, as a .vtp" -- "$tool" reference-points "$in/octa.off" \
  --out "$out/twice.vtp" --points "$out/./twice.vtp" --quiet
says "same file" "the same file twice message"
expect_absent "$out/twice.vtp" "two outputs on one file"
no_temporary "$out"

# --- a .vtp that cannot be written (file-size limit): a clear error, no crash, nothing kept ---
printf 'old vtp\n' >"$out/big.vtp"
cp "$out/big.vtp" "$tmp/big.before"
cp "$out/keep.seg" "$out/big.seg"
(ulimit -f 40 && exec "$tool" segment "$snake" --parts 3 --metric geodesic --seg "$out/big.seg" \
  --out "$out/big.vtp" --all-arrays --quiet) >"$tmp/out" 2>"$tmp/err"
code=$?
[ "$code" -eq 1 ]
check $? "a .vtp past the file-size limit: exit $code, expected 1 (no crash)"
says "big.vtp: cannot write \(File too large\)" "file-size limit message"
cmp -s "$out/big.vtp" "$tmp/big.before" && cmp -s "$out/big.seg" "$tmp/keep.before"
check $? "both old outputs are unchanged when the .vtp cannot be written"
no_temporary "$out"

# --- SIGINT/SIGTERM while writing: the temporaries go, the old outputs stay -------------------
# the FIFO nobody reads holds the command in its commit, after the files are staged
for sig in TERM INT; do
  rm -f "$out/stuck.vtp"
  mkfifo "$out/stuck.vtp"
  cp "$tmp/keep.before" "$out/sig.seg"
  # a background job of a script starts with SIGINT ignored; --default-signal gives it back
  env --default-signal=INT,TERM "$tool" segment "$in/octa.off" --parts 2 --metric geodesic \
    --seg "$out/sig.seg" --out "$out/stuck.vtp" --quiet >/dev/null 2>&1 &
  pid=$!
  # wait until the command has staged its files (the temporaries appear), at most 60 s
  for _ in $(seq 600); do
    ls -A "$out" | grep -q '\.tmp-' && break
    sleep 0.1
  done
  ls -A "$out" | grep -q '\.tmp-'
  check $? "SIG$sig: the command staged its outputs"
  kill -$sig $pid
  wait $pid
  code=$?
  expected=$([ $sig = TERM ] && echo 143 || echo 130)
  [ "$code" -eq "$expected" ]
  check $? "SIG$sig while writing: exit $code, expected $expected"
  cmp -s "$out/sig.seg" "$tmp/keep.before"
  check $? "SIG$sig: the old .seg is unchanged"
  [ -p "$out/stuck.vtp" ]
  check $? "SIG$sig: the FIFO is still a FIFO"
  no_temporary "$out"
done

finish
