#!/bin/sh
# atc-latency on the command line: usage errors (exit 2, naming the option), and a short real
# run against a started atc-advisor on the test's own domain over loopback: the JSON report's
# keys, every sample received, advisories measured with a trigger, the service stopped cleanly,
# and the --out CSV agreeing with the report.
set -u
latency="$1"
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
  "$latency" "$@" > "$dir/e.out" 2> "$dir/e.err"
  code=$?
  [ "$code" -eq 2 ] || fail "$name: exit $code, not 2: $(cat "$dir/e.err")"
  grep -q -- "$word" "$dir/e.err" || fail "$name: stderr does not name $word: $(cat "$dir/e.err")"
  [ -s "$dir/e.out" ] && fail "$name: wrote to stdout: $(cat "$dir/e.out")"
}

"$latency" --help > "$dir/help.out" 2>&1 || fail "--help exited $?"
for flag in --aircraft --update-hz --duration --profile --attach --json --out; do
  grep -q -- "$flag" "$dir/help.out" || fail "--help does not mention $flag"
done
expect_error "no --aircraft" "--aircraft"
expect_error "one aircraft" "--aircraft" --aircraft 1
expect_error "zero rate" "--update-hz" --aircraft 30 --update-hz 0
expect_error "negative duration" "--duration" --aircraft 30 --duration -5
expect_error "a profile that leaves the machine" "--profile" --aircraft 30 --profile multihost
expect_error "model with --attach" "--attach" --aircraft 30 --attach --model x.bin
expect_error "an --out that cannot be written" "--out" --aircraft 30 --out "$dir/no/such/dir.csv"

# A short run (the shipped model; the advisor finds deploy/config/advisor.toml from the root).
(cd "$root" && ATC_DDS_PROFILES="$root/deploy/dds" "$latency" --aircraft 30 --duration 6 \
  --warmup 2 --domain "$domain" --json --out "$dir/run.csv" > "$dir/run.json" 2> "$dir/run.err")
code=$?
[ "$code" -eq 0 ] || fail "run: exit $code: $(tail -5 "$dir/run.err")"
python3 - "$dir/run.json" "$dir/run.csv" <<'PY' || fail "run report: $(cat "$dir/run.json")"
import csv, json, sys
lines = open(sys.argv[1]).read().strip().splitlines()
r = json.loads(lines[-1])
keys = ["published", "p50_us", "p99_us", "max_us", "advisories", "excluded", "lost_samples",
        "republications", "compute_p50_us", "compute_p99_us", "service_p99_compute_us"]
missing = [k for k in keys if k not in r]
assert not missing, f"missing keys {missing}"
assert r["published"] >= 150, r["published"]  # 8 s of 30 slots, less the replacements
assert r["lost_samples"] == 0, r["lost_samples"]
assert r["advisories"] >= 10, r["advisories"]
assert 0 < r["p50_us"] <= r["p99_us"] <= r["max_us"], r
assert r["excluded"] == 0, r["excluded"]
assert r["verified_not_first"] == 0, r["verified_not_first"]
assert r["advisor_exit"] == 0, r["advisor_exit"]
rows = list(csv.DictReader(open(sys.argv[2])))
assert len(rows) == r["advisories"], (len(rows), r["advisories"])
latency = sorted(int(x["latency_us"]) for x in rows)
assert abs(latency[-1] - r["max_us"]) <= 1, (latency[-1], r["max_us"])
for x in rows:
    # A pair's own sample, or (a cluster of three) the third aircraft's, which advises the
    # cluster's other conflicts again.
    assert "~" in x["conflict_id"] and x["trigger_track_id"].startswith("PLT"), x
    assert (int(x["received_ns"]) - int(x["sent_ns"])) // 1000 == int(x["latency_us"]), x
    assert 0 < int(x["compute_us"]) <= int(x["latency_us"]), x
PY

[ "$failures" -eq 0 ] || exit 1
echo "atc-latency CLI: all checks passed"
