#!/bin/sh
# atc-eval: --help, --version, usage errors, the --json report of a baseline, bad model and
# scenario files. (The refusal of a model's training pool is tested in atm_evaluation_tests.)
set -u
eval_bin="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
program="$eval_bin"
. "$(dirname "$0")/usage_checks.sh"

"$eval_bin" --help > "$dir/help.out" 2>&1 || fail "--help exited $?"
for flag in --model --policy --scenarios --generate --seed --json --noise --perturb \
            --seed-uncertainty --search-checks-per-s --out --verify-top --verify-bounds; do
  grep -q -- "$flag" "$dir/help.out" || fail "--help does not mention $flag"
done
grep -q "sigma 40 m" "$dir/help.out" || fail "--help does not state the --noise figures"
"$eval_bin" --version > "$dir/version.out" 2>&1 || fail "--version exited $?"
grep -q "^atc-eval [0-9]" "$dir/version.out" || fail "--version: $(cat "$dir/version.out")"

expect_usage_error "unknown flag" "--bogus" --policy rules --generate 1 --seed 1 --bogus
expect_usage_error "unknown policy" "clever" --policy clever --generate 1 --seed 1
expect_usage_error "--generate without --seed" "--seed" --policy rules --generate 3
expect_usage_error "--model with --policy" "--policy" --model x.bin --policy rules --generate 1 --seed 1
expect_usage_error "no scenarios" "--scenarios" --policy rules
expect_usage_error "missing model file" "$dir/absent.bin" --model "$dir/absent.bin" --generate 1 --seed 1
printf 'not a model file at all, just some text\n' > "$dir/broken.bin"
expect_usage_error "broken model file" "$dir/broken.bin" --model "$dir/broken.bin" --generate 1 --seed 1
expect_usage_error "missing scenario file" "$dir/absent.jsonl" --policy rules --scenarios "$dir/absent.jsonl"
expect_usage_error "--verify-top with --policy" "--policy" --policy rules --verify-top 3 --generate 1 --seed 1
expect_usage_error "--verify-top 0" "--verify-top" --verify-top 0 --generate 1 --seed 1
expect_usage_error "--verify-bounds alone" "--verify-top" --verify-bounds --generate 1 --seed 1
printf '{"id": "x", "aircraft": 3}\n' > "$dir/bad.jsonl"
expect_usage_error "bad scenario line" "bad.jsonl" --policy rules --scenarios "$dir/bad.jsonl"

# Without --model or --policy: the shipped model, else exit 2 naming where it looked.
shipped="$(dirname "$eval_bin")/../../deploy/models/atc-dqn.bin"
if [ ! -f "$shipped" ] && [ ! -f /usr/share/atc/models/atc-dqn.bin ]; then
  expect_usage_error "no model found" "deploy/models/atc-dqn.bin" --generate 1 --seed 1
else
  echo "skip the no-model case: a model is installed"
fi

# The shipped model verified as the service verifies: named so, with its verification figures.
if [ -f "$shipped" ]; then
  "$eval_bin" --model "$shipped" --verify-top 3 --verify-bounds --generate 2 --seed 5 --json \
    > "$dir/verified.out" 2> "$dir/verified.err" ||
    fail "verified model exited $?: $(cat "$dir/verified.err")"
  python3 -c '
import json, sys
j = json.loads(open(sys.argv[1]).read().splitlines()[-1])
ok = (j["policy"] == "model-verified" and j["verify_top"] == 3 and j["verify_bounds"] is True
      and all(isinstance(j[k], int)
              for k in ("verified_first_ranked", "verified_beyond_top", "verified_nominal_only",
                        "verified_by_search",
                        "none_verified")))
sys.exit(0 if ok else 1)' "$dir/verified.out" || fail "verified report: $(cat "$dir/verified.out")"
else
  echo "skip the verified-model run: no shipped model at $shipped"
fi

# A baseline's report: the last stdout line is the JSON object, and nothing else is on stdout.
"$eval_bin" --policy rules --generate 3 --seed 5 --json --out "$dir/report.json" \
  > "$dir/rules.out" 2> "$dir/rules.err" || fail "rules exited $?: $(cat "$dir/rules.err")"
[ "$(wc -l < "$dir/rules.out")" -eq 1 ] || fail "--json: more than the JSON line on stdout"
tail -n 1 "$dir/rules.out" > "$dir/rules.json"
python3 -c '
import json, sys
j = json.load(open(sys.argv[1]))
def check(cond, what):
    if not cond:
        print("FAIL report:", what, json.dumps(j)); sys.exit(1)
num = (int, float)
check(j["scenarios"] == 3, "scenarios is not 3")
check(isinstance(j["success_rate"], num) and 0 <= j["success_rate"] <= 1, "success_rate")
check(isinstance(j["success_ci95"], list) and len(j["success_ci95"]) == 2 and
      all(isinstance(x, num) for x in j["success_ci95"]), "success_ci95")
check(j["success_ci95"][0] <= j["success_rate"] <= j["success_ci95"][1], "ci around the rate")
check(j["solvable"] is None, "solvable without a search")
check(isinstance(j["mean_reward"], num), "mean_reward")
check(set(j["by_category"]) == {"same", "reciprocal", "crossing"}, "by_category keys")
check(sum(c["count"] for c in j["by_category"].values()) == 3, "by_category counts")
a = j["actions"]
check(all(isinstance(a[k], int) for k in ("altitude", "speed", "heading", "offset", "direct")),
      "actions counts")
check(isinstance(a["altitude_m"], dict) and isinstance(a["speed_kt"], dict), "histograms")
check(a["altitude"] + a["speed"] + a["heading"] + a["none"] == j["solved"], "actions sum")
for k in ("min_h_m", "min_v_m"):
    check(set(j["min_sep"][k]) >= {"min", "p5", "median"}, "min_sep." + k)
check(isinstance(j["neighbour_losses"], int), "neighbour_losses")
check(j["decision_p50_us"] is None and j["decision_p99_us"] is None, "decision times of a baseline")
check(sum(j["periods_used"].values()) == 3, "periods_used")
check(j["search_budget_hits"] is None and j["reflown"] is None and j["reflown_losses"] is None,
      "search and reflown figures of a deterministic rules run")
check(j["policy"] == "rules" and j["model_id"] is None and j["encoder"] is None,
      "policy, model_id, encoder")
' "$dir/rules.json" || fail "the --json report"
python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); sys.exit(0 if len(j["episodes"]) == 3 else 1)' \
  "$dir/report.json" || fail "--out does not hold the 3 episodes"

# Without --json: a human-readable summary on stdout.
"$eval_bin" --policy noop --generate 2 --seed 5 > "$dir/noop.out" 2> "$dir/noop.err" ||
  fail "noop exited $?: $(cat "$dir/noop.err")"
grep -q "success" "$dir/noop.out" || fail "no summary: $(cat "$dir/noop.out")"

[ "$failures" -eq 0 ] && echo "eval_cli: all checks passed"
[ "$failures" -eq 0 ]
