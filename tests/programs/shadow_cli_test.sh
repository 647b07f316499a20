#!/bin/sh
# atc-shadow on the command line: --help, --version, usage errors with one line on stderr (no
# command, a recording that is missing or is not one, a configuration that cannot be used).
# Arguments: the program, the source tree.
set -u
program="$1"
source_dir="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
. "$(dirname "$0")/usage_checks.sh"

"$program" --help > "$dir/help.out" 2>&1 || fail "--help exited $?"
for word in evaluate "report.json" "alerts.csv"; do
  grep -q -- "$word" "$dir/help.out" || fail "--help does not mention $word"
done
"$program" evaluate --help > "$dir/help.out" 2>&1 || fail "evaluate --help exited $?"
for flag in RECORDING --out --config --json; do
  grep -q -- "$flag" "$dir/help.out" || fail "evaluate --help does not mention $flag"
done
"$program" --version > "$dir/version.out" 2>&1 || fail "--version exited $?"
grep -q "atc-shadow" "$dir/version.out" || fail "--version does not name the program"

expect_usage_error "no command" "evaluate"
expect_usage_error "no out" "--out" evaluate "$dir/none.db"
expect_usage_error "missing recording" "none.db" evaluate "$dir/none.db" --out "$dir/o"
printf 'not a database\n' > "$dir/text.db"
expect_usage_error "not a recording" "text.db" evaluate "$dir/text.db" --out "$dir/o"
printf '[separation]\nvertical_m = 5\n' > "$dir/bad.toml"
expect_usage_error "bad configuration" "separation.vertical_m" evaluate "$dir/text.db" \
  --out "$dir/o" --config "$dir/bad.toml"
[ -e "$dir/o/report.json" ] && fail "a report was written for a refused run"

[ "$failures" -eq 0 ] || exit 1
echo "ok: atc-shadow's command line"
