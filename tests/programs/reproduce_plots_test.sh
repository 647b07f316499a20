#!/bin/sh
# The figures and the summary of trainer/reproduce.sh, from real atc-eval reports and a real
# atc-train run (small: 3 scenarios, 60 steps).
set -u
eval_bin="$1"
train_bin="$2"
root="$3"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
if ! command -v gnuplot > /dev/null || ! command -v python3 > /dev/null; then
  echo "skip: gnuplot or python3 is not installed (deploy/install-deps.sh installs them)"
  exit 0
fi

mkdir -p "$dir/out/designed" "$dir/out/baselines" "$dir/out/sensitivity"
"$eval_bin" --policy rules --generate 3 --seed 5 --json --out "$dir/out/designed/model-episodes.json" \
  2> /dev/null | tail -n 1 > "$dir/out/designed/model.json" || fail "atc-eval exited $?"
cp "$dir/out/designed/model.json" "$dir/out/baselines/rules.json"
python3 "$root/trainer/plots/designed_figures.py" "$dir/out/designed/model-episodes.json" \
  "$dir/out/designed" || fail "designed_figures.py exited $?"
for f in command_mix altitude_values closest_approach_h_km; do
  head -c 4 "$dir/out/designed/$f.png" 2> /dev/null | grep -q PNG || fail "no $f.png"
done
[ "$(awk '{ n += $NF } END { print n }' "$dir/out/designed/command_mix.dat")" -eq \
  "$(python3 -c "import json; print(json.load(open('$dir/out/designed/model.json'))['solved'])")" ] ||
  fail "command_mix.dat does not count every solved scenario"

printf '[learner]\nlearning_starts = 10\n' > "$dir/c.toml"
"$train_bin" --config "$dir/c.toml" --generate 3 --seed 5 --steps 60 --out "$dir/out/reference" \
  --no-plots 2> /dev/null || fail "atc-train exited $?"
python3 "$root/trainer/plots/sensitivity_figures.py" "$dir/out/reference" "$dir/out/sensitivity" ||
  fail "sensitivity_figures.py exited $?"
head -c 4 "$dir/out/sensitivity/learning_rate_reward.png" 2> /dev/null | grep -q PNG ||
  fail "no learning_rate_reward.png"

python3 "$root/trainer/plots/summary.py" "$dir/out" > "$dir/summary.md" || fail "summary.py exited $?"
grep -q "^| rules | 3 | " "$dir/summary.md" || fail "the summary has no rules row: $(cat "$dir/summary.md")"

# What each policy asks of the controller, paired on the same scenarios.
"$eval_bin" --policy search --generate 3 --seed 5 --out "$dir/search-episodes.json" \
  > /dev/null 2>&1 || fail "atc-eval search exited $?"
python3 "$root/trainer/plots/controller_metrics.py" "$dir/out/designed/model-episodes.json" \
  "$dir/search-episodes.json" > "$dir/controller.md" || fail "controller_metrics.py exited $?"
grep -q "^| $dir/search-episodes.json | search | [0-3] / 3 | " "$dir/controller.md" &&
  grep -q "^| $dir/search-episodes.json | level_change_m | " "$dir/controller.md" ||
  fail "controller metrics: $(cat "$dir/controller.md")"
python3 "$root/trainer/plots/controller_metrics.py" "$dir/out/designed/model.json" \
  > /dev/null 2>&1 && fail "a report without episodes was taken"
# The signed-rank test against a hand count: ranks 1..6, W+ = 15, z = 4.5 / sqrt(22.75).
python3 -c '
import math, sys
sys.path.insert(0, sys.argv[1])
from controller_metrics import wilcoxon
n, w, z, p = wilcoxon([1, 2, 0, 3, 4, 5, -6])
assert (n, w) == (6, 15.0) and abs(z - 4.5 / math.sqrt(22.75)) < 1e-12, (n, w, z)
assert abs(p - math.erfc(z / math.sqrt(2))) < 1e-12
n, w, z, p = wilcoxon([2, -2, 2, 2])  # one tie group of 4: variance 7.5 - 60 / 48
assert (n, w) == (4, 7.5) and abs(z - (7.5 - 5) / math.sqrt(7.5 - 60 / 48)) < 1e-12, z
assert wilcoxon([0, 0]) is None
' "$root/trainer/plots" || fail "the signed-rank test"

# The factorial's summary: two arms of one seed each (the small run above, and one more), their
# validation reports on 3 scenarios, the arm chosen, McNemar's test and the learning curves.
mkdir -p "$dir/f"
cp -r "$dir/out/reference" "$dir/f/small-1"
"$train_bin" --config "$dir/c.toml" --generate 3 --seed 6 --steps 60 --out "$dir/f/other-1" \
  --no-plots 2> /dev/null || fail "atc-train exited $?"
for run in small-1 other-1; do
  "$eval_bin" --model "$dir/f/$run/model.bin" --generate 3 --seed 7 --json \
    --out "$dir/f/$run-validation-episodes.json" 2> /dev/null | tail -n 1 \
    > "$dir/f/$run-validation.json" || fail "atc-eval of $run exited $?"
done
python3 "$root/trainer/plots/factorial.py" "$dir/f" > "$dir/factorial.md" ||
  fail "factorial.py exited $?"
grep -q "^| small | 1 | " "$dir/factorial.md" && grep -q "^| other | 1 | " "$dir/factorial.md" &&
  grep -q "^Chosen on validation: " "$dir/factorial.md" &&
  grep -q "^| [a-z]* | 1 | [0-3] | [0-3] | " "$dir/factorial.md" ||
  fail "factorial summary: $(cat "$dir/factorial.md")"
head -c 4 "$dir/f/learning_curves.png" 2> /dev/null | grep -q PNG || fail "no learning_curves.png"
rm "$dir/f/other-1-validation-episodes.json"
python3 "$root/trainer/plots/factorial.py" "$dir/f" > /dev/null 2>&1 &&
  fail "a run without its validation episodes was taken"
# McNemar's exact test against hand counts: 0 and 5 discordant pairs, p = 2 / 32; 1 and 4,
# p = 2 x (1 + 5) / 32; equal counts, 1.
python3 -c '
import sys
sys.path.insert(0, sys.argv[1])
from factorial import mcnemar
assert abs(mcnemar(0, 5) - 2 / 32) < 1e-12 and abs(mcnemar(4, 1) - 12 / 32) < 1e-12
assert mcnemar(3, 3) == 1.0 and mcnemar(0, 0) == 1.0
' "$root/trainer/plots" || fail "the McNemar test"

[ "$failures" -eq 0 ] && echo "reproduce_plots: all checks passed"
[ "$failures" -eq 0 ]
