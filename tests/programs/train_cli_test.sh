#!/bin/sh
# atc-train: usage errors, the outputs of a small run, and the same model bit for bit from the same
# seed and configuration.
set -u
train="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
expect_usage_error() {  # expect_usage_error "what it should name" args...
  what="$1"
  shift
  "$train" "$@" > "$dir/out" 2> "$dir/err"
  code=$?
  [ "$code" -eq 2 ] || fail "exit $code (not 2) for: $*"
  grep -q -- "$what" "$dir/err" || fail "stderr does not name '$what' for: $* ($(cat "$dir/err"))"
}

"$train" --help > "$dir/help" || fail "--help exited $?"
grep -q -- "--seed" "$dir/help" || fail "--help does not document --seed"
"$train" --version | grep -q "^atc-train " || fail "--version does not name atc-train"
# --default-config needs neither --seed nor --out: it prints the reference profile and exits.
"$train" --default-config > "$dir/reference.toml" || fail "--default-config exited $?"
grep -qx "\[learner.prioritized_replay\]" "$dir/reference.toml" &&
  grep -qx "steps = 30000" "$dir/reference.toml" ||
  fail "--default-config does not print the reference profile: $(head -n 3 "$dir/reference.toml")"

expect_usage_error "seed" --generate 5 --out "$dir/x"
expect_usage_error "excludes" --generate 5 --scenarios /dev/null --seed 1 --out "$dir/x"
expect_usage_error "steps" --generate 5 --seed 1 --steps 0 --out "$dir/x"
printf '[learner]\nlearning_rat = 1e-3\n' > "$dir/typo.toml"
expect_usage_error "typo.toml:2: learner.learning_rat = 0.001: unknown key" --config "$dir/typo.toml" \
  --generate 5 --seed 1 --out "$dir/x"
printf '{"id": "s1", "aircraft": []}\n' > "$dir/bad.jsonl"
expect_usage_error "bad.jsonl:1" --scenarios "$dir/bad.jsonl" --seed 1 --out "$dir/x"

# A small run: learning starts early so that updates, target copies and checkpoints all happen.
printf '[learner]\nlearning_starts = 30\ntarget_update_interval = 50\n' > "$dir/small.toml"
run() {
  "$train" --config "$dir/small.toml" --generate 12 --seed "$1" --steps 160 --checkpoints 100,160 \
    --out "$2" $3 2> "$2.err"
}
run 4 "$dir/a" "" || fail "the small run exited $?: $(cat "$dir/a.err")"
for f in model.bin train.csv run.json curves.csv curves.gp checkpoints/model-100.bin \
         checkpoints/model-160.bin; do
  [ -s "$dir/a/$f" ] || fail "no $f"
done
head -n 1 "$dir/a/train.csv" | grep -qx "step,reward,max_q,success,loss,epsilon,periods,scenario" ||
  fail "train.csv header: $(head -n 1 "$dir/a/train.csv")"
[ "$(wc -l < "$dir/a/train.csv")" -gt 30 ] || fail "train.csv holds fewer than 30 episodes"
grep -q "steps/s" "$dir/a.err" || fail "no progress on stderr"
python3 - "$dir/a/run.json" << 'PY' || fail "run.json lacks the configuration, seeds, revision or pool"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["config"]["learner"]["learning_starts"] == 30
assert len(r["config_hash"]) == 64
assert set(r["seeds"]) >= {"seed", "network-init", "exploration", "replay", "scenario-order"}
assert r["git_revision"] and r["pool"]["source"] == "generate" and r["pool"]["seed"] == 4
assert r["pool"]["count"] == 12 and len(r["pool"]["digest"]) == 64
PY
if command -v gnuplot > /dev/null; then
  for f in reward.png max_q.png; do
    head -c 4 "$dir/a/$f" 2> /dev/null | grep -q "PNG" || fail "$f is not a PNG"
  done
else
  echo "skip plots: gnuplot is not installed"
fi

# Same seed and configuration: the same model, bit for bit; another seed: another model.
run 4 "$dir/b" --no-plots || fail "the second run exited $?"
cmp -s "$dir/a/model.bin" "$dir/b/model.bin" || fail "the same seed gave a different model.bin"
cmp -s "$dir/a/train.csv" "$dir/b/train.csv" || fail "the same seed gave a different train.csv"
run 5 "$dir/c" --no-plots || fail "the third run exited $?"
cmp -s "$dir/a/model.bin" "$dir/c/model.bin" && fail "another seed gave the same model.bin"

# Supervised on start-state labels: atc-label's file for the pool, or exit 2 naming the mismatch.
label="$(dirname "$train")/atc-label"
"$label" --generate 6 --seed 8 --out "$dir/g8.labels.jsonl" > /dev/null 2>&1 ||
  fail "atc-label exited $?"
expect_usage_error "excludes" --start-labels "$dir/g8.labels.jsonl" --steps 10 --generate 6 \
  --seed 8 --out "$dir/x"
expect_usage_error "--start-labels" --epochs 3 --generate 6 --seed 8 --out "$dir/x"
expect_usage_error "digest" --start-labels "$dir/g8.labels.jsonl" --generate 6 --seed 9 \
  --out "$dir/x"
"$train" --start-labels "$dir/g8.labels.jsonl" --generate 6 --seed 8 --epochs 4 \
  --out "$dir/s" 2> "$dir/s.err" || fail "the supervised run exited $?: $(cat "$dir/s.err")"
[ -s "$dir/s/model.bin" ] || fail "the supervised run wrote no model.bin"
[ "$(head -n 1 "$dir/s/epochs.csv")" = "epoch,loss,start_success" ] &&
  [ "$(wc -l < "$dir/s/epochs.csv")" -eq 5 ] || fail "epochs.csv: $(cat "$dir/s/epochs.csv")"
python3 - "$dir/s/run.json" << 'PY' || fail "run.json lacks the supervised settings or the pool"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["supervised"]["epochs"] == 4 and r["supervised"]["open_target"] == 0
assert r["supervised"]["start_labels"].endswith("g8.labels.jsonl")
assert r["pool"]["seed"] == 8 and r["pool"]["count"] == 6
PY

# DQN from the supervised network: the run names its warm start; refused with --start-labels,
# or from a file that is no model.
"$train" --config "$dir/small.toml" --warm-start "$dir/s/model.bin" --generate 12 --seed 4 \
  --steps 60 --checkpoints 60 --no-plots --out "$dir/w" 2> "$dir/w.err" ||
  fail "the warm-started run exited $?: $(cat "$dir/w.err")"
python3 - "$dir/w/run.json" << 'PY' || fail "run.json does not name the warm start"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["warm_start"]["model"].endswith("s/model.bin") and len(r["warm_start"]["model_id"]) == 12
PY
expect_usage_error "excludes" --warm-start "$dir/s/model.bin" --start-labels "$dir/g8.labels.jsonl" \
  --generate 6 --seed 8 --out "$dir/x"
printf 'not a model\n' > "$dir/broken.bin"
expect_usage_error "broken.bin" --warm-start "$dir/broken.bin" --generate 6 --seed 8 --out "$dir/x"

# DQN with label targets, on the relative encoder: the run names both; labels of another pool are
# refused naming the digest, and label targets go with DQN only.
printf '[learner]\nlearning_starts = 30\n[network]\nencoder = "relative"\n' > "$dir/relative.toml"
"$train" --config "$dir/relative.toml" --label-targets "$dir/g8.labels.jsonl" --generate 6 --seed 8 \
  --steps 60 --checkpoints 60 --no-plots --out "$dir/lt" 2> "$dir/lt.err" ||
  fail "the label-targets run exited $?: $(cat "$dir/lt.err")"
python3 - "$dir/lt/run.json" << 'PY' || fail "run.json does not name the label targets and the encoder"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["label_targets"]["start_labels"].endswith("g8.labels.jsonl")
assert r["config"]["network"]["encoder"] == "relative"
PY
expect_usage_error "digest" --label-targets "$dir/g8.labels.jsonl" --generate 6 --seed 9 \
  --steps 10 --out "$dir/x"
expect_usage_error "excludes" --label-targets "$dir/g8.labels.jsonl" \
  --start-labels "$dir/g8.labels.jsonl" --generate 6 --seed 8 --out "$dir/x"

[ "$failures" -eq 0 ] && echo "train_cli: all checks passed"
[ "$failures" -eq 0 ]
