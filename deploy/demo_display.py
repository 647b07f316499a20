#!/usr/bin/env python3
"""What a controller would read in the demo: atc-echo's JSON lines of atm/conflicts and
atm/advisories (merged on stdin; an advisory is the object with "ranked") as one line per
conflict and per advisory change, in data time, then a summary.

usage: demo_display.py < tagged-lines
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


def main():
    seen, states, advised, verified, compute = set(), {}, 0, 0, []
    resolved, triggers = set(), set()
    now_ns = None  # the newest data time seen (conflicts carry only their detection time)
    for line in sys.stdin:
        try:
            j = json.loads(line)
        except ValueError:
            continue
        if "ranked" not in j:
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
            print(f"{clock(j['time_ns'])} advisory {j['conflict_id']} ({basis}, loss in "
                  f"{ahead:.0f} s): {ranked}", flush=True)
    compute.sort()
    pct = lambda q: compute[min(len(compute) - 1, int(q * len(compute)))] if compute else 0
    print(f"summary: {len(seen)} conflicts, {advised} advisories, "
          f"{100.0 * verified / advised if advised else 0:.0f} % with a verified first "
          f"resolution, {len(resolved)} resolved after a clearance; compute (sample arrival to "
          f"advisory, first publications) p50 {pct(0.5)} us, p99 {pct(0.99)} us")


if __name__ == "__main__":
    main()
