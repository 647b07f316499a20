#!/bin/sh
# atc-loop on the command line: usage errors (exit 2, naming the option), and a real run of two
# generated scenarios on the test's own domain: the JSON report's keys and their consistency,
# the losses of conflicts.csv agreeing with the report, the topics recorded, the programs' logs,
# and atc-shadow evaluate's losses on its recording agreeing with atc-loop's on the tracks.
set -u
loop="$1"
root="$2"
domain="$3"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

expect_error() {
  name="$1"
  word="$2"
  shift 2
  "$loop" "$@" > "$dir/e.out" 2> "$dir/e.err"
  code=$?
  [ "$code" -eq 2 ] || fail "$name: exit $code, not 2: $(cat "$dir/e.err")"
  grep -q -- "$word" "$dir/e.err" || fail "$name: stderr does not name $word: $(cat "$dir/e.err")"
  [ -s "$dir/e.out" ] && fail "$name: wrote to stdout: $(cat "$dir/e.out")"
}

"$loop" --help > "$dir/help.out" 2>&1 || fail "--help exited $?"
for flag in --scenarios --generate --seed --plausible --model --no-model --delay --reaction-delay \
            --act-delay --noise --perturb --min-warning --max-duration --domain --profile --out \
            --json; do
  grep -q -- "$flag" "$dir/help.out" || fail "--help does not mention $flag"
done
"$loop" --version | grep -q "^atc-loop " || fail "--version"
expect_error "no scenarios" "--scenarios"
expect_error "both sources" "--generate" --scenarios x.jsonl --generate 2
expect_error "a negative delay" "--delay" --generate 1 --delay -1
expect_error "a profile that leaves the machine" "--profile" --generate 1 --profile multihost
expect_error "a domain out of range" "--domain" --generate 1 --domain 300
expect_error "model and no model" "--no-model" --generate 1 --model x.bin --no-model
echo '{"id": "s1"}' > "$dir/bad.jsonl"
expect_error "a broken scenario file" "bad.jsonl" --scenarios "$dir/bad.jsonl"

# Two generated plausible scenarios with the shipped model (the advisor finds
# deploy/config/advisor.toml from the root), flown in the loop.
(cd "$root" && ATC_DDS_PROFILES="$root/deploy/dds" "$loop" --generate 2 --seed 7 --plausible \
  --domain "$domain" --json --out "$dir/out" > "$dir/run.json" 2> "$dir/run.err")
code=$?
[ "$code" -eq 0 ] || fail "run: exit $code: $(tail -5 "$dir/run.err")"
[ "$(grep -c '^atc-loop: [12]/2 ' "$dir/run.err")" -eq 2 ] || fail "no progress line per scenario"
python3 - "$dir/run.json" "$dir/out" <<'PY' || fail "run report: $(cat "$dir/run.json")"
import csv, json, os, sys
r = json.loads(open(sys.argv[1]).read().strip().splitlines()[-1])
out = sys.argv[2]
keys = ["scenarios", "baseline_losses", "resolvable", "resolved", "losses_present",
        "losses_unresolved", "losses_induced", "tracks_losses_present",
        "tracks_losses_unresolved", "tracks_losses_induced", "conflicts", "conflicts_advised", "advisories",
        "clearances", "conflicts_never_verified", "verified_lead_s_p50", "withdrawn_verified",
        "data_s", "wall_s", "scenarios_per_minute"]
missing = [k for k in keys if k not in r]
assert not missing, f"missing keys {missing}"
assert r["scenarios"] == 2, r
assert r["baseline_losses"] > 0 and r["resolvable"] > 0, r  # the designated pairs lose separation
assert r["resolved"] <= r["resolvable"] <= r["baseline_losses"], r
assert r["conflicts"] > 0 and r["conflicts_advised"] > 0 and r["advisories"] > 0, r
assert r["clearances"] > 0, r
assert 0 < r["verified_lead_s_p50"] <= 330, r
assert r["data_s"] >= 2 * 600, r  # each past its designated loss's window
rows = list(csv.DictReader(open(os.path.join(out, "conflicts.csv"))))
assert rows and list(rows[0].keys()) == [
    "scenario", "pair", "baseline_losses", "loop_losses", "classes", "first_advisory_s",
    "first_verified_s", "clearances", "withdrawn_verified", "min_h_m", "min_v_m"], rows[0]
classes = [c for row in rows for c in row["classes"].split(";") if c]
for name in ("present", "unresolved", "induced"):
    assert classes.count(name) == r["losses_" + name], (name, classes, r)
base = [b for row in rows for b in row["baseline_losses"].split(";") if b]
assert len(base) == r["baseline_losses"], (base, r)
assert sum(int(row["withdrawn_verified"]) for row in rows) <= r["withdrawn_verified"], r
assert len({row["scenario"] for row in rows}) == 2, rows
for name in ("conflicts.jsonl", "advisories.jsonl", "clearances.jsonl"):
    lines = open(os.path.join(out, name)).read().splitlines()
    assert lines, name
    json.loads(lines[0])
assert len(open(os.path.join(out, "scenarios.jsonl")).read().splitlines()) == 2
for log in ("atc-advisor.log", "atc-controller.log", "atc-sim.log", "atc-record.log"):
    assert os.path.exists(os.path.join(out, log)), log
PY
# What it flew is a recording that atc-shadow evaluate judges: the same losses on the tracks.
# The first scenario again, its clearances too late to act on (the controller's delay past the
# loss; the advisor still verifies for 10 s to act): its designated loss is flown, so that there
# is a loss to agree on.
(cd "$root" && ATC_DDS_PROFILES="$root/deploy/dds" "$loop" --generate 1 --seed 7 --plausible \
  --delay 900 --act-delay 10 --domain "$domain" --json --out "$dir/late" > "$dir/late.json" \
  2> "$dir/late.err") \
  || fail "late run: $(tail -5 "$dir/late.err")"
for run in out late; do
  "$(dirname "$loop")/atc-shadow" evaluate "$dir/$run/recording.db" --out "$dir/$run/shadow" \
    --json > "$dir/$run.shadow.json" 2> "$dir/$run.shadow.err" ||
    fail "atc-shadow evaluate $run: $(cat "$dir/$run.shadow.err")"
done
python3 - "$dir/run.json" "$dir/out.shadow.json" "$dir/late.json" "$dir/late.shadow.json" <<'PY' \
  || fail "atc-loop and atc-shadow disagree"
import json, sys
def last(path):
    return json.loads(open(path).read().strip().splitlines()[-1])
for loop_path, shadow_path in ((sys.argv[1], sys.argv[2]), (sys.argv[3], sys.argv[4])):
    loop, shadow = last(loop_path), last(shadow_path)
    on_tracks = sum(loop["tracks_losses_" + c] for c in ("present", "unresolved", "induced"))
    assert shadow["actual_losses"] == on_tracks, (loop_path, shadow["actual_losses"], on_tracks)
    assert shadow["flights"] > 0 and shadow["alerts"] > 0, shadow
    print(loop_path, "losses on the tracks: atc-loop", on_tracks, "atc-shadow",
          shadow["actual_losses"])
assert last(sys.argv[4])["actual_losses"] > 0, "the late run flew no loss"
PY
# --plausible gives the scenarios atc-sim gives for the same N and S.
"$(dirname "$loop")/atc-sim" scenarios --generate 2 --seed 7 --plausible > "$dir/sim.jsonl" \
  || fail "atc-sim scenarios --plausible"
cmp -s "$dir/sim.jsonl" "$dir/out/scenarios.jsonl" \
  || fail "atc-loop --plausible flew other scenarios than atc-sim scenarios --plausible gives"

# A program that dies mid-run fails the run at once, naming it (exit 1), and leaves nothing behind.
(cd "$root" && ATC_DDS_PROFILES="$root/deploy/dds" "$loop" --generate 20 --seed 7 \
  --domain "$domain" > "$dir/killed.out" 2> "$dir/killed.err") &
loop_pid=$!
advisor=""
for _ in $(seq 1 100); do
  # This run's own (a child of its atc-loop): an earlier run's may still be on its way out.
  parent=$(pgrep -f "atc-loop --generate 20 --seed 7 " | head -1)
  advisor=""
  [ -n "$parent" ] && advisor=$(pgrep -P "$parent" -f "atc-advisor --domain $domain " | head -1)
  [ -n "$advisor" ] && grep -q "^atc-loop: 1/20 " "$dir/killed.err" && break
  sleep 0.1
done
if [ -z "$advisor" ]; then
  fail "no atc-advisor of the second run"
else
  kill -9 "$advisor"
fi
for _ in $(seq 1 100); do kill -0 "$loop_pid" 2> /dev/null || break; sleep 0.1; done
if kill -0 "$loop_pid" 2> /dev/null; then
  fail "atc-loop still runs 10 s after its atc-advisor died"
  kill "$loop_pid"
fi
wait "$loop_pid"
code=$?
[ "$code" -eq 1 ] || fail "a dead atc-advisor: exit $code, not 1"
grep -q "atc-advisor exited" "$dir/killed.err" || fail "no word of the dead atc-advisor: $(tail -3 "$dir/killed.err")"
sleep 0.5
pgrep -f "(atc-sim run|atc-controller).*--domain $domain " > /dev/null && fail "programs left running"

# Stopped by SIGTERM while it flies: it stops the programs it started, and says so.
(cd "$root" && ATC_DDS_PROFILES="$root/deploy/dds" exec "$loop" --generate 2 --seed 1001 \
  --domain "$domain" > "$dir/stopped.out" 2> "$dir/stopped.err") &
loop_pid=$!
for _ in $(seq 1 300); do
  grep -q "flying\|1/2" "$dir/stopped.err" 2> /dev/null && pgrep -f "atc-sim run.*--domain $domain " > /dev/null && break
  sleep 0.1
done
kill -TERM "$loop_pid"
for _ in $(seq 1 100); do kill -0 "$loop_pid" 2> /dev/null || break; sleep 0.1; done
if kill -0 "$loop_pid" 2> /dev/null; then
  fail "atc-loop still runs 10 s after SIGTERM"
  kill -9 "$loop_pid"
fi
wait "$loop_pid"
code=$?
[ "$code" -eq 1 ] || fail "stopped by SIGTERM: exit $code, not 1"
grep -q "stopped" "$dir/stopped.err" || fail "no word of the stop: $(tail -3 "$dir/stopped.err")"
sleep 0.5
pgrep -f "(atc-sim run|atc-advisor|atc-controller).*--domain $domain " > /dev/null \
  && fail "programs left running after SIGTERM"

[ "$failures" -eq 0 ] || exit 1
echo "atc-loop: all checks passed"
