# Sourced by the programs' command-line tests (the caller sets `program`, the binary, and `dir`,
# a scratch directory): fail() counts a failure in `failures`; expect_usage_error NAME WORD
# ARGS... runs the program with ARGS and wants exit 2, one stderr line naming WORD, and nothing on
# stdout.
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

expect_usage_error() {
  name="$1"
  word="$2"
  shift 2
  "$program" "$@" > "$dir/u.out" 2> "$dir/u.err"
  code=$?
  [ "$code" -eq 2 ] || fail "$name: exit $code, not 2: $(cat "$dir/u.err")"
  grep -q -- "$word" "$dir/u.err" || fail "$name: stderr does not name $word: $(cat "$dir/u.err")"
  [ "$(wc -l < "$dir/u.err")" -eq 1 ] || fail "$name: not one line on stderr: $(cat "$dir/u.err")"
  [ -s "$dir/u.out" ] && fail "$name: wrote to stdout: $(cat "$dir/u.out")"
}
