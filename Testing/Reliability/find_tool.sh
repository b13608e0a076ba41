# Sourced by the Reliability scripts (needs $root, the repository): sets `tool` to $TOOL, else
# to the first of build-rel/bin/partaware and build/bin/partaware that exists; exits with
# status 2 when there is none.
tool=${TOOL:-}
if [ -z "$tool" ]; then
  for t in "$root/build-rel/bin/partaware" "$root/build/bin/partaware"; do
    [ -x "$t" ] && { tool=$t; break; }
  done
fi
[ -x "$tool" ] || { echo "no partaware tool (set TOOL)" >&2; exit 2; }
