#!/bin/sh
# atc-shadow on the command line: --help, --version, usage errors with one line on stderr (no
# command, a recording that is missing or is not one, a configuration that cannot be used, run's
# options), and a source the gateway cannot read named with exit 2.
# Arguments: the program, the source tree, a DDS domain of its own.
set -u
program="$1"
source_dir="$2"
domain="$3"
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

"$program" run --help > "$dir/help.out" 2>&1 || fail "run --help exited $?"
for flag in SOURCE --out --config --model --from --to --rate --fast --time-shift --shift-seed \
  --sbs-timezone --domain --profile --json; do
  grep -q -- "$flag" "$dir/help.out" || fail "run --help does not mention $flag"
done
source="opensky:$dir/none.json"
expect_usage_error "run without a source" "SOURCE" run --out "$dir/r"
expect_usage_error "run at a rate and fast" "--fast" run "$source" --out "$dir/r" --rate 5 --fast
expect_usage_error "run from a bad time" "--from" run "$source" --out "$dir/r" --from yesterday
expect_usage_error "run with too many copies" "--time-shift" run "$source" --out "$dir/r" \
  --time-shift 10000
expect_usage_error "run on an operational profile" "--profile" run "$source" --out "$dir/r" \
  --profile multihost
# A domain that another run holds (its lock taken here by flock(1)) is refused before anything runs.
exec 9> "${TMPDIR:-/tmp}/atc-domain-$domain.lock"
flock -n 9 || fail "the test could not lock domain $domain"
expect_usage_error "run on a domain held" "in use by another run" run "$source" --out "$dir/r" \
  --domain "$domain"
exec 9>&-
# The gateway finds the source missing: atc-shadow exits 2 and says so (after its progress line).
"$program" run "$source" --out "$dir/r" --domain "$domain" > "$dir/u.out" 2> "$dir/u.err"
code=$?
[ "$code" -eq 2 ] || fail "a missing source: exit $code, not 2: $(cat "$dir/u.err")"
tail -n 1 "$dir/u.err" | grep -q "none.json" || fail "a missing source is not named: $(cat "$dir/u.err")"
[ -e "$dir/r/recording.db" ] && fail "a recording was made of a missing source"

[ "$failures" -eq 0 ] || exit 1
echo "ok: atc-shadow's command line"
