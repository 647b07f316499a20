#!/bin/sh
# atc-advisor on the command line: --help, --version, --check-config of the shipped
# configuration, and exit code 2 with a message naming the problem for a bad configuration, a
# missing --config file, a DDS profile that is not there and a garbage model file.
set -u
advisor=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
root="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

# expect_error NAME WORD ARGS...: exit 2, stderr naming WORD, nothing on stdout.
expect_error() {
  name="$1"
  word="$2"
  shift 2
  (cd "$dir" && "$advisor" "$@" > "$dir/e.out" 2> "$dir/e.err")
  code=$?
  [ "$code" -eq 2 ] || fail "$name: exit $code, not 2: $(cat "$dir/e.err")"
  grep -q -- "$word" "$dir/e.err" || fail "$name: stderr does not name $word: $(cat "$dir/e.err")"
  [ -s "$dir/e.out" ] && fail "$name: wrote to stdout: $(cat "$dir/e.out")"
}

"$advisor" --help > "$dir/help.out" 2>&1 || fail "--help exited $?"
for flag in --config --domain --profile --model --no-model --log-level --check-config; do
  grep -q -- "$flag" "$dir/help.out" || fail "--help does not mention $flag"
done
"$advisor" --version 2>&1 | grep -q "^atc-advisor [0-9]" || fail "--version"

# The shipped configuration and model check out, from the project root.
(cd "$root" && "$advisor" --check-config > "$dir/check.json" 2> "$dir/check.err") ||
  fail "--check-config exited $?: $(cat "$dir/check.err")"
python3 -c '
import json, sys
j = json.load(open(sys.argv[1]))
ok = j["source"].endswith("deploy/config/advisor.toml") and j["advice"]["k"] == 3 and \
     isinstance(j["model_id"], str) and len(j["model_id"]) == 12 and \
     j["dds"]["profile_file"].endswith("deploy/dds/local.xml")
sys.exit(0 if ok else 1)' "$dir/check.json" || fail "--check-config output: $(cat "$dir/check.json")"

printf '[advice]\nk = 9\n' > "$dir/bad.toml"
expect_error "k out of range" "advice.k" --config "$dir/bad.toml" --check-config
printf '[advice]\nkk = 3\n' > "$dir/unknown.toml"
expect_error "unknown key" "advice.kk" --config "$dir/unknown.toml" --check-config
expect_error "missing --config" "$dir/absent.toml" --config "$dir/absent.toml" --check-config
printf 'not a model at all\n' > "$dir/garbage.bin"
expect_error "--model with --no-model" "--no-model" --no-model --model "$dir/garbage.bin" --check-config
expect_error "garbage model" "garbage.bin" --model "$dir/garbage.bin" --check-config
expect_error "bad domain" "--domain" --domain 999 --check-config
expect_error "a profile that is not there" "nosuch" --profile nosuch --check-config
expect_error "a profile that is not there, running" "nosuch" --profile nosuch --no-model
expect_error "bad flag" "--bogus" --bogus

[ "$failures" -eq 0 ] && echo "advisor_cli: all checks passed"
[ "$failures" -eq 0 ]
