# Shared helpers of the tool test scripts. Source it after reading the arguments: it makes $tmp
# (removed on exit), counts $pass and $fail, and `finish` ends the script with the count.
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0

# ok RESULT DESCRIPTION: counts a check (RESULT 0 = passed), showing the last stderr on failure
ok() {
  if [ "$1" -eq 0 ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: $2"
    sed 's/^/    /' "$tmp/err" 2>/dev/null | head -5
  fi
}
# want CODE PATTERN DESCRIPTION -- COMMAND...: exit CODE and, unless PATTERN is "", PATTERN
# (grep -E) in stdout+stderr (kept in $tmp/out and $tmp/err)
want() {
  local code=$1 pattern=$2 what=$3
  shift 4
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -ne "$code" ]; then
    ok 1 "$what: exit $got, expected $code"
  elif [ -n "$pattern" ] && ! grep -qE -- "$pattern" "$tmp/out" "$tmp/err"; then
    ok 1 "$what: no '$pattern' in the output"
  else
    ok 0 ""
  fi
}
# expect CODE DESCRIPTION -- COMMAND...
expect() {
  local code=$1 what=$2
  shift 3
  want "$code" "" "$what" -- "$@"
}
# expect_text PATTERN DESCRIPTION: the last command's output contains PATTERN (basic grep)
expect_text() {
  grep -q -- "$1" "$tmp/err" "$tmp/out"
  ok $? "$2: no '$1' in the output"
}
# says PATTERN DESCRIPTION: the same with an extended pattern (grep -E)
says() {
  grep -qE -- "$1" "$tmp/err" "$tmp/out"
  ok $? "$2: no '$1' in the output"
}
# expect_absent FILE DESCRIPTION: FILE was not written
expect_absent() {
  [ ! -e "$1" ]
  ok $? "$2: $1 was written"
}
# no_temporary DIR: no temporary file of the atomic writer left in DIR
no_temporary() {
  ! ls -A "$1" | grep -q '\.tmp-'
  ok $? "temporary file left in $1"
}
finish() {
  echo "$pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
