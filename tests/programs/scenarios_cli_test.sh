#!/bin/sh
# atc-sim scenarios: the --stats --json report, the file it writes, and scenarios on real airways.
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
