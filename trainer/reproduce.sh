#!/bin/sh
# Reproduces the paper's experiments (trainer/README.md, "Reproduction") in resumable stages: a
# stage's step is skipped when its output exists, so an interrupted run goes on where it stopped.
#
#   trainer/reproduce.sh [-o OUT] [STAGE ...]
#
# Stages (all, in this order, when none is named):
#   reference    atc-train with the reference profile, seed 1, 16,865 generated scenarios
#   table5       the reference run's checkpoints on the held-out 1,000 (seed 1001)
#   baselines    the model verified as the service verifies it, noop, random, rules and search
#                on the same 1,000
#   designed     the model (alone and verified) on tests/data/designed_100.jsonl, with the
#                distribution plots
#   sensitivity  full runs varying the learning rate, the discount and p_fail (figures 5, 6)
#   sets         the model (alone and verified) and the baselines on a dense and a blocked set
#                (other generator settings)
#   factorial    issue 17, part 4: encoder (grid, relative) x targets (TD, label targets) x seeds
#                1, 2, 3 on one pool (seed 1's 16,865, labelled once), every run's network alone
#                on the validation set (2,000, seed 1003); OUT/factorial/summary.md names the arm
#                chosen, with McNemar's tests and the learning curves
#   summary      OUT/summary.md from everything above
# Binaries come from build/bin (run `make` first). Needs python3 and gnuplot for the summary and
# the plots.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/bin"
out="$root/out/reproduce"
if [ "${1:-}" = "-o" ]; then
  out="$2"
  shift 2
fi
stages="${*:-reference table5 baselines designed sensitivity sets factorial summary}"
mkdir -p "$out"
log() { echo "reproduce: $(date -u +%H:%M:%S) $*" >&2; }
# claim NAME: true if this process may produce NAME. Two processes may run the script at once
# (one per core, each with its own stages): a lock directory keeps them off each other's work.
# An interrupted run leaves OUT/NAME.lock behind; remove it to redo that step.
claim() {
  mkdir -p "$(dirname "$out/$1")"
  if mkdir "$out/$1.lock" 2> /dev/null; then
    return 0
  fi
  log "$1: $out/$1.lock exists (another run has it, or remove it): skipped"
  return 1
}

held_out="--generate 1000 --seed 1001"  # never trained on: the training pools use seed 1
validation="--generate 2000 --seed 1003"  # the set arms are chosen on
model="$out/reference/model.bin"
verified="--verify-top 3 --verify-bounds"  # the model as the service uses it ("model-verified")

# eval NAME ARGS...: atc-eval --json into OUT/NAME.json (the report) and NAME-episodes.json.
evaluate() {
  name="$1"
  shift
  if [ -s "$out/$name.json" ]; then
    log "$name: done before"
    return
  fi
  claim "$name" || return 0
  log "$name: atc-eval $*"
  start=$(date +%s)
  "$bin/atc-eval" "$@" --json --out "$out/$name-episodes.json" > "$out/$name.out" 2> "$out/$name.err"
  tail -n 1 "$out/$name.out" > "$out/$name.json"
  rmdir "$out/$name.lock"
  log "$name: $(($(date +%s) - start)) s"
}

# train NAME ARGS...: atc-train into OUT/NAME/ (skipped when OUT/NAME/model.bin exists).
train() {
  name="$1"
  shift
  if [ -s "$out/$name/model.bin" ]; then
    log "$name: trained before"
    return
  fi
  claim "$name" || return 0
  log "$name: atc-train $*"
  start=$(date +%s)
  "$bin/atc-train" "$@" --out "$out/$name" 2> "$out/$name.log"
  rmdir "$out/$name.lock"
  log "$name: $(($(date +%s) - start)) s"
}

for stage in $stages; do
  case "$stage" in
    reference)
      train reference --seed 1
      ;;
    table5)
      for k in 1000 5000 10000 20000 30000; do
        evaluate "table5/model-$k" --model "$out/reference/checkpoints/model-$k.bin" $held_out
      done
      ;;
    baselines)
      evaluate baselines/model --model "$model" $held_out --noise --perturb
      evaluate baselines/model-verified --model "$model" $verified $held_out --noise --perturb
      for p in noop random rules search; do
        evaluate "baselines/$p" --policy "$p" $held_out
      done
      ;;
    designed)
      evaluate designed/model --model "$model" --scenarios "$root/tests/data/designed_100.jsonl"
      evaluate designed/model-verified --model "$model" $verified \
        --scenarios "$root/tests/data/designed_100.jsonl"
      python3 "$root/trainer/plots/designed_figures.py" "$out/designed/model-episodes.json" \
        "$out/designed"
      ;;
    sensitivity)
      # Each a full run from the reference profile with one key changed (figures 5 and 6).
      for c in "$root"/trainer/profiles/sensitivity/*.toml; do
        train "sensitivity/$(basename "$c" .toml)" --config "$c" --seed 1
      done
      python3 "$root/trainer/plots/sensitivity_figures.py" "$out/reference" "$out/sensitivity"
      ;;
    sets)
      if [ ! -s "$out/sets/dense.jsonl" ]; then
        mkdir -p "$out/sets"
        "$bin/atc-sim" scenarios --generate 1000 --seed 900200 --aircraft 25-30 \
          --out "$out/sets/dense.jsonl" 2> /dev/null
        "$bin/atc-sim" scenarios --generate 1000 --seed 900300 --blocked-share 1 \
          --out "$out/sets/blocked.jsonl" 2> /dev/null
      fi
      for set in dense blocked; do
        evaluate "sets/$set-model" --model "$model" --scenarios "$out/sets/$set.jsonl"
        evaluate "sets/$set-model-verified" --model "$model" $verified \
          --scenarios "$out/sets/$set.jsonl"
        for p in noop random rules search; do
          evaluate "sets/$set-$p" --policy "$p" --scenarios "$out/sets/$set.jsonl"
        done
      done
      ;;
    factorial)
      f="$out/factorial"
      mkdir -p "$f"
      if [ ! -s "$f/g1.labels.jsonl" ] && claim factorial/g1; then
        "$bin/atc-sim" scenarios --generate 16865 --seed 1 --out "$f/g1.jsonl" 2> /dev/null
        log "factorial: atc-label on the pool"
        "$bin/atc-label" --scenarios "$f/g1.jsonl" --out "$f/g1.labels.jsonl" 2> "$f/g1.labels.log"
        rmdir "$f/g1.lock"
      fi
      for encoder in grid relative; do
        config="$root/trainer/profiles/reference.toml"
        [ "$encoder" = relative ] && config="$root/trainer/profiles/encoders/relative.toml"
        for targets in td labels; do
          extra=""
          [ "$targets" = labels ] && extra="--label-targets $f/g1.labels.jsonl"
          for seed in 1 2 3; do
            arm="factorial/$encoder-$targets-$seed"
            # shellcheck disable=SC2086
            train "$arm" --config "$config" --scenarios "$f/g1.jsonl" --seed "$seed" $extra --no-plots
            evaluate "$arm-validation" --model "$out/$arm/model.bin" $validation
          done
        done
      done
      python3 "$root/trainer/plots/factorial.py" "$f" > "$f/summary.md"
      log "factorial: $f/summary.md"
      ;;
    summary)
      python3 "$root/trainer/plots/summary.py" "$out" > "$out/summary.md"
      log "summary: $out/summary.md"
      ;;
    *)
      echo "reproduce: unknown stage '$stage'" >&2
      exit 2
      ;;
  esac
done
