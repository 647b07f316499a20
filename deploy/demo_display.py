#!/usr/bin/env python3
"""What a controller would read in the demo: atc-echo's JSON lines of atm/conflicts,
atm/advisories and atm/clearances (merged on stdin; an advisory is the object with "ranked", a
clearance the one with "issued_by") as one line per conflict, per advisory change and per
clearance, in data time, then a summary; with atc-loop's --json report, the losses of
separation flown and without advice, classed as atc-loop classes them.

usage: demo_display.py [LOOP_REPORT] < merged-lines
"""
import json
import sys
from datetime import datetime, timezone

STATE = {"CONFLICT_PREDICTED": "predicted", "CONFLICT_RESOLVING": "resolving",
         "CONFLICT_ENDED": "ended"}
CATEGORY = {"CATEGORY_SAME": "same track", "CATEGORY_RECIPROCAL": "reciprocal",
            "CATEGORY_CROSSING": "crossing"}


def clock(ns):
    return datetime.fromtimestamp(int(ns) / 1e9, tz=timezone.utc).strftime("%H:%M:%S")


def instruction(clearance):
    """A clearance's command in SI units (the ICD's Clearance fields)."""
    kind = clearance["kind"].replace("CMD_", "").lower().replace("_", " ")
    if kind in ("climb", "descend"):
        return f"{kind} to {clearance['target']:.0f} m"
    if kind in ("speed up", "slow down"):
        return f"{kind} to {clearance['target']:.0f} m/s CAS"
    if kind == "direct to":
        return f"direct to {clearance['waypoint']}"
    if kind.startswith("offset"):
        return f"{kind} {abs(clearance['change']):.0f} m"
    return kind


def main():
    seen, states, advised, verified, compute = set(), {}, 0, 0, []
    resolved, triggers = set(), set()
    now_ns = None  # the newest data time seen (conflicts carry only their detection time)
    for line in sys.stdin:
        try:
            j = json.loads(line)
        except ValueError:
            continue
        if "issued_by" in j:
            print(f"{clock(j['issued_time_ns'])} clearance {j['callsign']} {instruction(j)}"
                  f" ({j['conflict_id'] or 'no conflict'}, by {j['issued_by']})", flush=True)
        elif "ranked" not in j:
            cid, state = j["conflict_id"], STATE.get(j["state"], j["state"])
            if states.get(cid) == state:
                continue
            states[cid] = state
            seen.add(cid)
            if state == "resolving":
                resolved.add(cid)
            ahead = (int(j["los_time_ns"]) - int(j["detected_time_ns"])) / 1e9
            when = max(int(j["detected_time_ns"]), now_ns or 0)
            print(f"{clock(when)} conflict {cid} {CATEGORY.get(j['category'], '')}"
                  f" {state}" + (f", loss {ahead:.0f} s ahead" if state == "predicted" else ""),
                  flush=True)
        elif j["ranked"]:
            now_ns = max(int(j["time_ns"]), now_ns or 0)
            advised += 1
            first = j["ranked"][0]
            verified += 1 if first["verified"] else 0
            trigger = (j["conflict_id"], j["trigger_track_id"], j["trigger_time_ns"])
            if j["trigger_track_id"] and trigger not in triggers:  # republications apart
                triggers.add(trigger)
                compute.append(int(j["compute_us"]))
            ahead = (int(j["los_time_ns"]) - int(j["time_ns"])) / 1e9
            ranked = "; ".join(("[v] " if r["verified"] else "[ ] ") + r["text"] for r in j["ranked"])
            basis = j["basis"].replace("BASIS_", "").lower()
            why = j["unverified"].replace("UNVERIFIED_", "").lower().replace("_", " ")
            print(f"{clock(j['time_ns'])} advisory {j['conflict_id']} ({basis}, loss in "
                  f"{ahead:.0f} s" + ("" if why == "none" else f", none verified: {why}") +
                  f"): {ranked}", flush=True)
    compute.sort()
    pct = lambda q: compute[min(len(compute) - 1, int(q * len(compute)))] if compute else 0
    print(f"summary: {len(seen)} conflicts, {advised} advisories, "
          f"{100.0 * verified / advised if advised else 0:.0f} % with a verified first "
          f"resolution, {len(resolved)} resolved after a clearance; compute (sample arrival to "
          f"advisory, first publications) p50 {pct(0.5)} us, p99 {pct(0.99)} us")
    if len(sys.argv) > 1:
        print_losses(sys.argv[1])


def print_losses(report_path):
    """atc-loop's classes of the losses of separation flown, against its baseline."""
    with open(report_path) as f:
        r = json.loads(f.read().strip().splitlines()[-1])
    print(f"losses of separation (true states, 1 s): {r['baseline_losses']} without advice "
          f"({r['resolvable']} resolvable, {r['resolved']} resolved with advice); with advice "
          f"{r['losses_present'] + r['losses_unresolved'] + r['losses_induced']}: "
          f"{r['losses_present']} present at the start, {r['losses_unresolved']} unresolved, "
          f"{r['losses_induced']} induced; {r['clearances']} clearances, "
          f"{r['withdrawn_verified']} verified resolutions withdrawn ({r['scenarios']} scenarios "
          f"in {r['wall_s']:.0f} s)")


if __name__ == "__main__":
    main()
