# Shared helpers of the tool test scripts (sourced; they set $tmp, $pass and $fail first).

# expect CODE DESCRIPTION -- COMMAND...   (stderr of the command is kept in $tmp/err)
expect() {
  local want=$1 what=$2
  shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -eq "$want" ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: $what: exit $got, expected $want"
    sed 's/^/    /' "$tmp/err" | head -5
  fi
}
# expect_text PATTERN DESCRIPTION: the last command's stderr+stdout contains PATTERN
expect_text() {
  if grep -q -- "$1" "$tmp/err" "$tmp/out"; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: $2: no '$1' in the output"
    sed 's/^/    /' "$tmp/err" | head -5
  fi
}
expect_absent() {
  if [ -e "$1" ]; then
    fail=$((fail + 1))
    echo "FAIL: $2: $1 was written"
  else
    pass=$((pass + 1))
  fi
}
