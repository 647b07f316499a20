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

[ "$failures" -eq 0 ] && echo "reproduce_plots: all checks passed"
[ "$failures" -eq 0 ]
