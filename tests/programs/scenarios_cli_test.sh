#!/bin/sh
# atc-sim scenarios: the --stats --json report, the file it writes, the options of a differently
# configured generator (--mix, --aircraft, --blocked-share, --level-change-share), and scenarios
# on real airways.
set -u
sim="$1"
shared="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

"$sim" scenarios --generate 5 --seed 77 --out "$dir/s.jsonl" --stats --json > "$dir/stats.out" 2> "$dir/stats.err" ||
  fail "scenarios exited $?: $(cat "$dir/stats.err")"
last=$(tail -n 1 "$dir/stats.out")
for key in count aircraft_min aircraft_max t_los_s_min t_los_s_max categories same reciprocal crossing \
           level_change_share blocked_share leg_km_median crossing_deg_median wall_s; do
  echo "$last" | grep -q "\"$key\":" || fail "--stats --json has no key $key: $last"
done
echo "$last" | grep -q '"count":5' || fail "count is not 5: $last"
[ "$(wc -l < "$dir/s.jsonl")" -eq 5 ] || fail "the file does not hold 5 lines"
grep -q '"id":"g77_000004"' "$dir/s.jsonl" || fail "ids are not g<seed>_<index>"
# The same N and S give the same scenarios.
"$sim" scenarios --generate 5 --seed 77 --out "$dir/again.jsonl" 2> /dev/null
cmp -s "$dir/s.jsonl" "$dir/again.jsonl" || fail "the same --generate and --seed gave other scenarios"
# The written file reads back (atc-sim detect names each scenario).
[ "$("$sim" detect --scenarios "$dir/s.jsonl" | grep -c '"id":"g77_')" -eq 5 ] || fail "detect did not read the 5 scenarios back"

# A differently configured generator (evaluation sets). --mix: exact counts per category.
count_categories() {
  python3 -c 'import json, sys, collections
c = collections.Counter(json.loads(l)["conflict"]["category"] for l in open(sys.argv[1]) if l.strip())
print("same:%d,reciprocal:%d,crossing:%d" % (c["same"], c["reciprocal"], c["crossing"]))' "$1"
}
"$sim" scenarios --mix same:3,reciprocal:5,crossing:2 --seed 900 --out "$dir/mix.jsonl" 2> "$dir/mix.err" ||
  fail "--mix exited $?: $(cat "$dir/mix.err")"
[ "$(wc -l < "$dir/mix.jsonl")" -eq 10 ] || fail "--mix same:3,reciprocal:5,crossing:2 did not give 10 lines"
got=$(count_categories "$dir/mix.jsonl")
[ "$got" = "same:3,reciprocal:5,crossing:2" ] || fail "--mix gave the categories $got"
"$sim" scenarios --mix crossing:2,same:1 --generate 3 --seed 900 --out "$dir/mix3.jsonl" 2> /dev/null ||
  fail "--mix with --generate equal to its sum exited $?"
got=$(count_categories "$dir/mix3.jsonl")
[ "$got" = "same:1,reciprocal:0,crossing:2" ] || fail "--mix crossing:2,same:1 gave the categories $got"
"$sim" scenarios --mix same:3,reciprocal:5,crossing:2 --generate 11 --seed 900 > /dev/null 2> "$dir/mismatch.err"
rc=$?
[ $rc -eq 2 ] || fail "--mix with a --generate other than its sum exited $rc, not 2"
grep -q -- '--mix' "$dir/mismatch.err" || fail "the --mix/--generate mismatch does not name --mix: $(cat "$dir/mismatch.err")"

# --aircraft: every aircraft written is in the box at the conflict time (the generator keeps only
# those), so MIN..MAX bounds the scenario's whole aircraft list.
"$sim" scenarios --aircraft 25-30 --generate 6 --seed 900 --out "$dir/dense.jsonl" --stats --json \
  > "$dir/dense.out" 2> "$dir/dense.err" || fail "--aircraft 25-30 exited $?: $(cat "$dir/dense.err")"
python3 -c 'import json, sys
n = [len(json.loads(l)["aircraft"]) for l in open(sys.argv[1]) if l.strip()]
sys.exit(0 if len(n) == 6 and min(n) >= 25 and max(n) <= 30 else 1)' "$dir/dense.jsonl" ||
  fail "--aircraft 25-30 gave scenarios outside 25..30 aircraft: $(tail -n 1 "$dir/dense.out")"
tail -n 1 "$dir/dense.out" | grep -Eq '"aircraft_min":(2[5-9]|30),' || fail "--aircraft 25-30: $(tail -n 1 "$dir/dense.out")"

# --blocked-share 1: in every scenario a neighbour blocks a +-300 m change (the blocked set).
"$sim" scenarios --blocked-share 1 --generate 10 --seed 900 --stats --json > "$dir/blocked.out" 2> "$dir/blocked.err" ||
  fail "--blocked-share 1 exited $?: $(cat "$dir/blocked.err")"
tail -n 1 "$dir/blocked.out" | grep -q '"blocked_share":1.0[,}]' ||
  fail "--blocked-share 1 did not give a blocked share of 1: $(tail -n 1 "$dir/blocked.out")"
"$sim" scenarios --level-change-share 1 --generate 4 --seed 900 --stats --json > "$dir/change.out" 2> /dev/null ||
  fail "--level-change-share 1 exited $?"
tail -n 1 "$dir/change.out" | grep -q '"level_change_share":1.0[,}]' ||
  fail "--level-change-share 1: $(tail -n 1 "$dir/change.out")"

# Bad values: exit 2 and a message naming the option.
for bad in "--mix same:x" "--mix bogus:3" "--mix same:1,same:2" "--mix same:0" "--aircraft 1-5" \
           "--aircraft 12-5" "--aircraft 5-61" "--aircraft 25" "--blocked-share 1.5" \
           "--blocked-share -0.1" "--level-change-share 2" "--level-change-share nan"; do
  opt=${bad%% *}
  # shellcheck disable=SC2086  # the value is split into option and argument on purpose
  "$sim" scenarios $bad --generate 1 --seed 900 > /dev/null 2> "$dir/bad.err"
  rc=$?
  [ $rc -eq 2 ] || fail "scenarios $bad exited $rc, not 2"
  grep -q -- "$opt" "$dir/bad.err" || fail "scenarios $bad: the message does not name $opt: $(cat "$dir/bad.err")"
done

awy="$shared/realdata/airways_traffic/earth_awy.dat"
if [ -f "$awy" ]; then
  echo "$last" | grep -q '"real_china_leg_km_median":[0-9]' || fail "no real-airway figures beside --stats: $last"
  "$sim" scenarios --airways "$awy" --region 22,42,105,123 --generate 3 --seed 5 --stats --json \
    > "$dir/real.out" 2> "$dir/real.err" || fail "real airways exited $?: $(cat "$dir/real.err")"
  tail -n 1 "$dir/real.out" | grep -q '"count":3' || fail "real airways: $(tail -n 1 "$dir/real.out")"
  "$sim" scenarios --airways "$awy" --region 22,42,north,123 --generate 1 --seed 5 > /dev/null 2>&1
  [ $? -eq 2 ] || fail "a malformed --region is not a usage error (exit 2)"
else
  echo "skip real airways: $awy is absent"
fi
[ "$failures" -eq 0 ] && echo "scenarios_cli: all checks passed"
[ "$failures" -eq 0 ]
