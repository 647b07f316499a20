#!/usr/bin/env python3
"""What each policy asks of the controller, from atc-eval reports with their episodes
(atc-eval --out FILE), and paired tests between them on the same scenarios.

usage: controller_metrics.py REPORT.json [REPORT.json ...]

Prints two Markdown tables. Per report: scenarios, solved, and over the episodes solved by every
report (equal safety): commands per conflict, level changes per conflict, total level change
(m) per conflict, and the pair's closest approach beyond the minima (p50 of the horizontal
distance over 10 km while within 300 m vertically; p50 of the vertical distance over 300 m while
within 10 km). Then each report against the first: the Wilcoxon signed-rank test of the
per-scenario differences in commands and in total level change (normal approximation with the
tie correction; zero differences dropped), with the number of scenarios that differ.
"""
import json
import math
import sys

LEVEL_KINDS = ("climb", "descend")


def load(path):
    with open(path) as f:
        report = json.load(f)
    if "episodes" not in report:
        sys.exit(f"{path}: no episodes (write it with atc-eval --out FILE)")
    return report


def per_episode(e):
    commands = e["commands"]
    levels = [c for c in commands if c["kind"] in LEVEL_KINDS]
    return {
        "commands": len(commands),
        "level_changes": len(levels),
        "level_change_m": sum(abs(c["change"]) for c in levels),
        "margin_h_km": None if e.get("min_h_m") is None else (e["min_h_m"] - 10000.0) / 1000.0,
        "margin_v_m": None if e.get("min_v_m") is None else e["min_v_m"] - 300.0,
    }


def median(values):
    values = sorted(v for v in values if v is not None)
    if not values:
        return None
    mid = len(values) // 2
    return values[mid] if len(values) % 2 else (values[mid - 1] + values[mid]) / 2.0


def wilcoxon(differences):
    """Two-sided signed-rank test: (differing scenarios, W+, z, p); None when all are equal."""
    d = [x for x in differences if x != 0]
    n = len(d)
    if n == 0:
        return None
    order = sorted(range(n), key=lambda i: abs(d[i]))
    ranks = [0.0] * n
    ties = 0.0
    i = 0
    while i < n:
        j = i
        while j + 1 < n and abs(d[order[j + 1]]) == abs(d[order[i]]):
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = (i + j) / 2.0 + 1.0
        t = j - i + 1
        ties += t ** 3 - t
        i = j + 1
    w_plus = sum(r for r, x in zip(ranks, d) if x > 0)
    mean = n * (n + 1) / 4.0
    variance = n * (n + 1) * (2 * n + 1) / 24.0 - ties / 48.0
    z = 0.0 if variance <= 0 else (w_plus - mean) / math.sqrt(variance)
    return n, w_plus, z, math.erfc(abs(z) / math.sqrt(2.0))


def main(paths):
    reports = [load(p) for p in paths]
    ids = [e["id"] for e in reports[0]["episodes"]]
    for path, r in zip(paths, reports):
        if [e["id"] for e in r["episodes"]] != ids:
            sys.exit(f"{path}: not the scenarios of {paths[0]}, in the same order")
    solved_by_all = [i for i in range(len(ids)) if all(r["episodes"][i]["solved"] for r in reports)]
    figures = [[per_episode(r["episodes"][i]) for i in solved_by_all] for r in reports]

    print(f"Over the {len(solved_by_all)} of {len(ids)} scenarios every report solves:\n")
    print("| report | policy | solved | commands per conflict | level changes per conflict "
          "| total level change per conflict (m) | margin h p50 (km) | margin v p50 (m) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    n = max(len(solved_by_all), 1)
    for path, r, f in zip(paths, reports, figures):
        mh, mv = median(x["margin_h_km"] for x in f), median(x["margin_v_m"] for x in f)
        print(f"| {path} | {r['policy']} | {r['solved']} / {r['scenarios']} | "
              f"{sum(x['commands'] for x in f) / n:.3f} | "
              f"{sum(x['level_changes'] for x in f) / n:.3f} | "
              f"{sum(x['level_change_m'] for x in f) / n:.1f} | "
              f"{'-' if mh is None else f'{mh:.1f}'} | {'-' if mv is None else f'{mv:.0f}'} |")
    if len(reports) < 2:
        return
    print(f"\nAgainst {paths[0]} (Wilcoxon signed-rank, two-sided, per-scenario differences):\n")
    print("| report | figure | scenarios that differ | W+ | z | p |")
    print("| --- | --- | --- | --- | --- | --- |")
    for path, f in zip(paths[1:], figures[1:]):
        for key in ("commands", "level_change_m"):
            test = wilcoxon([b[key] - a[key] for a, b in zip(figures[0], f)])
            if test is None:
                print(f"| {path} | {key} | 0 | - | - | - |")
            else:
                k, w, z, p = test
                print(f"| {path} | {key} | {k} | {w:.1f} | {z:.2f} | {p:.3g} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
