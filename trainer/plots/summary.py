#!/usr/bin/env python3
"""A Markdown summary of trainer/reproduce.sh's reports (OUT/**/*.json from atc-eval --json).

usage: summary.py OUT_DIR
"""
import json
import os
import sys

PAPER_TABLE5 = {1000: 51.0, 5000: 97.9, 10000: 99.2, 20000: 100.0, 30000: 100.0}
# "model-verified": the model as the service uses it (atc-eval --verify-top 3 --verify-bounds).
POLICIES = ("model", "model-verified", "noop", "random", "rules", "search")


def load(path):
    try:
        with open(path) as f:
            return json.loads(f.read().strip().splitlines()[-1])
    except (OSError, ValueError, IndexError):
        return None


def row(name, r):
    ci = r["success_ci95"]
    mix = r["actions"]
    return (f"| {name} | {r['scenarios']} | {100 * r['success_rate']:.1f} % "
            f"[{100 * ci[0]:.1f}, {100 * ci[1]:.1f}] | {r['mean_reward']:.3f} | "
            f"{mix['altitude']} / {mix['heading']} / {mix['speed']} | {r['neighbour_losses']} | "
            f"{r['reflown_losses'] if r['reflown_losses'] is not None else '-'} |")


def table(title, entries):
    lines = [f"### {title}", "",
             "| policy | scenarios | success [95 % CI] | mean reward | first command alt / hdg / spd "
             "| neighbour losses | re-flown losses |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for name, r in entries:
        if r is not None:
            lines.append(row(name, r))
    return "\n".join(lines) + "\n"


def main():
    out = sys.argv[1]
    print("## Reproduction summary\n")
    t5 = ["### Table 5 (held-out 1,000, seed 1001)", "",
          "| steps | success (ours) | paper | mean reward (ours) |", "| --- | --- | --- | --- |"]
    for k, paper in PAPER_TABLE5.items():
        r = load(f"{out}/table5/model-{k}.json")
        if r is not None:
            t5.append(f"| {k} | {100 * r['success_rate']:.1f} % | {paper} % | {r['mean_reward']:.3f} |")
    print("\n".join(t5) + "\n")
    print(table("Baselines on the held-out 1,000",
                [(p, load(f"{out}/baselines/{p}.json"))
                 for p in POLICIES]))
    print(table("Designed set (tests/data/designed_100.jsonl)",
                [(p, load(f"{out}/designed/{p}.json")) for p in ("model", "model-verified")]))
    for s in ("dense", "blocked"):
        print(table(f"{s} set", [(p, load(f"{out}/sets/{s}-{p}.json")) for p in POLICIES]))


if __name__ == "__main__":
    main()
