#!/bin/sh
# atc-label: --help, --version, usage errors, a generated pool's labels and a scenario file's
# labels beside it.
set -u
label_bin="$1"
sim_bin="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
program="$label_bin"
. "$(dirname "$0")/usage_checks.sh"

"$label_bin" --help > "$dir/help.out" 2>&1 || fail "--help exited $?"
for flag in --scenarios --generate --seed --plausible --config --out --threads --json; do
  grep -q -- "$flag" "$dir/help.out" || fail "--help does not mention $flag"
done
"$label_bin" --version > "$dir/version.out" 2>&1 || fail "--version exited $?"
grep -q "^atc-label [0-9]" "$dir/version.out" || fail "--version: $(cat "$dir/version.out")"

expect_usage_error "unknown flag" "--bogus" --generate 1 --seed 1 --out "$dir/x" --bogus
expect_usage_error "no scenarios" "--scenarios" --out "$dir/x"
expect_usage_error "--generate without --seed" "--seed" --generate 3 --out "$dir/x"
expect_usage_error "a generated pool without --out" "--out" --generate 1 --seed 1
expect_usage_error "missing scenario file" "$dir/absent.jsonl" --scenarios "$dir/absent.jsonl"
printf '[learner]\nsteps = "many"\n' > "$dir/bad.toml"
expect_usage_error "bad configuration" "learner.steps" --config "$dir/bad.toml" --generate 1 \
  --seed 1 --out "$dir/x"
expect_usage_error "unwritable labels file" "$dir/none/labels.jsonl" --generate 1 --seed 1 \
  --out "$dir/none/labels.jsonl"

# A generated pool: the summary as JSON on the last stdout line, the file with a header and one
# line per scenario.
"$label_bin" --generate 2 --seed 5 --out "$dir/g5.labels.jsonl" --json > "$dir/g5.out" \
  2> "$dir/g5.err" || fail "labelling exited $?: $(cat "$dir/g5.err")"
python3 -c '
import json, sys
s = json.loads(open(sys.argv[1]).read().splitlines()[-1])
lines = open(sys.argv[2]).read().splitlines()
header = json.loads(lines[0])
labels = [json.loads(l) for l in lines[1:]]
ok = (s["scenarios"] == 2 and 0 <= s["resolvable"] <= 2 and sum(s["outcomes"].values()) == 80
      and header["start_labels"] == 1 and header["actions"] == 40
      and header["pool"]["source"] == "generate" and header["pool"]["seed"] == 5
      and [l["id"] for l in labels] == ["g5_000000", "g5_000001"]
      and all(len(l["outcomes"]) == 40 and len(l["rewards"]) == 40 for l in labels))
sys.exit(0 if ok else 1)' "$dir/g5.out" "$dir/g5.labels.jsonl" ||
  fail "generated labels: $(cat "$dir/g5.out")"

# A scenario file: its labels go beside it unless --out says otherwise.
"$sim_bin" scenarios --generate 2 --seed 6 --out "$dir/pool.jsonl" > /dev/null 2>&1 ||
  fail "atc-sim scenarios exited $?"
"$label_bin" --scenarios "$dir/pool.jsonl" --threads 1 > "$dir/file.out" 2> "$dir/file.err" ||
  fail "labelling a file exited $?: $(cat "$dir/file.err")"
[ "$(wc -l < "$dir/pool.jsonl.labels.jsonl")" -eq 3 ] ||
  fail "no labels beside the scenario file: $(ls "$dir")"
grep -q "2 scenarios labelled into $dir/pool.jsonl.labels.jsonl" "$dir/file.out" ||
  fail "summary: $(cat "$dir/file.out")"

[ "$failures" -eq 0 ] || exit 1
echo "atc-label: all checks passed"
