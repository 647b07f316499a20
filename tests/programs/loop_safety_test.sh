#!/bin/sh
# The service safe in its own loop: atc-loop flies seeded plausible scenarios (and one where
# neighbours fly on both adjacent levels of a pair aircraft), and the scenarios of the 200-sets
# where each cause fixed so far gave a loss (a cluster of three, a chain of four, a same-track pair
# advised the same step twice, a cleared descent flown twice for a later conflict, a cleared offset
# kept first when its conflict came back, a resume predicted to the level of a replaced descent) or
# a verified resolution was withdrawn (a chain advised as its aircraft settled, a clearance's
# prediction made only at the next sample, a later conflict verified while an earlier one near it
# was searched, a command verified together with another that only a text named, a later conflict
# verified with an earlier one's instruction that lapsed when that conflict ended uncleared), with
# the shipped model, twice. Fails on any induced or unresolved loss of separation (on the true
# states), and in the two runs on any verified first resolution withdrawn or conflict never
# verified; asserts that the set had resolvable losses and that clearances were given; both runs
# class every loss the same. A third run flies a quicker controller (2 s) and pilot (1 s) than the
# 10 s to act the service verifies for: a command verified for any start in those 10 s must keep
# separation then too (and the plan that flies a clearance, taken before the clearance itself, must
# not become the level a resume returns to). A fourth flies, with surveillance noise, the blocked
# scenario where a resolution's second command was taken as flown by a later conflict after the
# first alone had resolved its own (it was never cleared; the later conflict's loss came
# unresolved), and where two resumes, 300 m apart, were each verified with the other flown at once:
# cleared together, the upper one began first (2 of 3 runs gave an induced loss before an
# instructed aircraft was flown from both ends of the time to act). And the dense scenario where a
# resolution's second command for a partner was taken as flown by later conflicts though the
# partner's next conflict, advising "no further instruction", never gave it (an unresolved loss).
set -u
loop="$1"
sim="$2"
root="$3"
domain="$4"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

"$sim" scenarios --generate 3 --seed 1001 --plausible --out "$dir/plausible.jsonl" \
  || fail "atc-sim scenarios --plausible"
"$sim" scenarios --generate 1 --seed 2001 --plausible --blocked-share 1 --block-both-levels \
  --out "$dir/both_levels.jsonl" || fail "atc-sim scenarios --block-both-levels"
cat "$dir/plausible.jsonl" "$dir/both_levels.jsonl" > "$dir/base.jsonl"
"$sim" scenarios --generate 106 --seed 1001 --plausible 2> /dev/null \
  | grep -E '"id": ?"g1001_000(028|031|067|093|105)"' > "$dir/fixed.jsonl"
"$sim" scenarios --generate 119 --seed 2001 --plausible --blocked-share 1 2> /dev/null \
  | grep -E '"id": ?"g2001_000(051|052|062|118)"' >> "$dir/fixed.jsonl"
"$sim" scenarios --generate 179 --seed 2001 --plausible --blocked-share 1 2> /dev/null \
  | grep -E '"id": ?"g2001_000178"' > "$dir/noisy.jsonl"
"$sim" scenarios --generate 53 --seed 3001 --plausible --aircraft 25-30 2> /dev/null \
  | grep -E '"id": ?"g3001_000052"' >> "$dir/noisy.jsonl"
[ "$(wc -l < "$dir/noisy.jsonl")" -eq 2 ] || fail "the 2 noisy scenarios"
[ "$(wc -l < "$dir/fixed.jsonl")" -eq 9 ] || fail "the 9 scenarios of the causes fixed"
cat "$dir/base.jsonl" "$dir/fixed.jsonl" > "$dir/set.jsonl"

for run in 1 2 3 4; do
  quick=""
  flown="$dir/set.jsonl"
  [ "$run" -eq 3 ] && quick="--delay 2 --reaction-delay 1 --act-delay 10" && flown="$dir/base.jsonl"
  [ "$run" -eq 4 ] && quick="--noise" && flown="$dir/noisy.jsonl"
  # shellcheck disable=SC2086 # $quick is several words
  (cd "$root" && ATC_DDS_PROFILES="$root/deploy/dds" "$loop" --scenarios "$flown" \
    --domain "$domain" $quick --json --out "$dir/run$run" > "$dir/run$run.json" \
    2> "$dir/run$run.err")
  code=$?
  [ "$code" -eq 0 ] || fail "run $run: exit $code: $(tail -5 "$dir/run$run.err")"
done

python3 - "$dir" <<'PY' || fail "the loop's losses"
import csv, json, os, sys
d = sys.argv[1]
reports, classes = [], []
for run in (1, 2, 3, 4):
    r = json.loads(open(os.path.join(d, f"run{run}.json")).read().strip().splitlines()[-1])
    reports.append(r)
    rows = csv.DictReader(open(os.path.join(d, f"run{run}", "conflicts.csv")))
    rows = list(rows)
    classes.append(sorted((row["scenario"], row["pair"], row["classes"]) for row in rows
                          if row["classes"]))
    for row in rows:
        if row["withdrawn_verified"] != "0" or (row["first_advisory_s"] and
                                                 not row["first_verified_s"]):
            print(f"run {run}: {row['scenario']} {row['pair']}: withdrawn "
                  f"{row['withdrawn_verified']}, first verified at {row['first_verified_s'] or '-'}")
    for scenario, pair, kinds in classes[-1]:
        print(f"run {run}: {scenario} {pair}: {kinds}")
    print(f"run {run}: {r['scenarios']} scenarios, {r['baseline_losses']} baseline losses "
          f"({r['resolvable']} resolvable, {r['resolved']} resolved), present "
          f"{r['losses_present']}, unresolved {r['losses_unresolved']}, induced "
          f"{r['losses_induced']}, clearances {r['clearances']}, withdrawn "
          f"{r['withdrawn_verified']}, never verified {r['conflicts_never_verified']}")
ok = True
for run, r in enumerate(reports, 1):
    if r["scenarios"] != {1: 13, 2: 13, 3: 4, 4: 2}[run]:
        print(f"run {run}: {r['scenarios']} scenarios flown"); ok = False
    if r["resolvable"] == 0 or r["clearances"] == 0:
        print(f"run {run}: nothing to resolve or no clearance: the test proves nothing"); ok = False
    for name in ("unresolved", "induced"):
        if r["losses_" + name] != 0:
            print(f"run {run}: {r['losses_' + name]} {name} losses"); ok = False
    if r["resolved"] != r["resolvable"]:
        print(f"run {run}: {r['resolvable'] - r['resolved']} resolvable losses not resolved")
        ok = False
    for name in ("withdrawn_verified", "conflicts_never_verified"):
        if run < 3 and r[name] != 0:
            print(f"run {run}: {name} {r[name]}"); ok = False
if classes[0] != classes[1]:  # the same delays
    print(f"the runs class the losses differently: {classes[0]} and {classes[1]}"); ok = False
sys.exit(0 if ok else 1)
PY

[ "$failures" -eq 0 ] || exit 1
echo "atc-loop safety: ok"
