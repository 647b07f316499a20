#!/usr/bin/env python3
"""The factorial of trainer/reproduce.sh (issue 17, part 4): each arm's network alone on the
validation set, per seed and over its seeds, the arm chosen, McNemar's test between arms on the
same scenarios, and every arm's learning curve on one figure.

usage: factorial.py DIR

DIR holds one training run per arm and seed, DIR/ARM-SEED/ (atc-train's curves.csv), and its
validation report with episodes, DIR/ARM-SEED-validation.json and
DIR/ARM-SEED-validation-episodes.json (atc-eval --json --out). Prints Markdown; writes
DIR/curves.gp and, when gnuplot is installed, DIR/learning_curves.png (the success rate of the
last 100 training episodes against the step, one line per run).

The arm chosen is the one with the highest mean validation success over its seeds (then the
highest mean reward). McNemar's exact test compares two arms seed by seed: b scenarios solved by
the chosen arm's run only, c by the other's only, p = the two-sided binomial tail of min(b, c)
in b + c draws at one half.
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys

RUN = re.compile(r"^(?P<arm>.+)-(?P<seed>\d+)$")


def wilson(solved, n, z=1.959963984540054):
    if n == 0:
        return (0.0, 1.0)
    p = solved / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def mcnemar(b, c):
    """Two-sided exact p of McNemar's test with b and c discordant pairs."""
    n = b + c
    if n == 0:
        return 1.0
    k = min(b, c)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2**n
    return min(1.0, 2 * tail)


def load_runs(folder):
    runs = {}
    for name in sorted(os.listdir(folder)):
        m = RUN.match(name)
        if not m or not os.path.isdir(os.path.join(folder, name)):
            continue
        report = os.path.join(folder, name + "-validation.json")
        episodes = os.path.join(folder, name + "-validation-episodes.json")
        if not (os.path.exists(report) and os.path.exists(episodes)):
            sys.exit(f"{folder}/{name}: no validation report ({report}, {episodes})")
        with open(report) as f:
            r = json.loads(f.read().strip().splitlines()[-1])
        with open(episodes) as f:
            solved = {e["id"]: e["solved"] for e in json.load(f)["episodes"]}
        runs.setdefault(m["arm"], {})[int(m["seed"])] = {
            "name": name, "report": r, "solved": solved}
    if not runs:
        sys.exit(f"{folder}: no ARM-SEED runs")
    return runs


def mean(values):
    return sum(values) / len(values)


def arm_table(runs):
    print("| arm | seed | success [95 % CI] | mean reward | neighbour losses | model |")
    print("| --- | --- | --- | --- | --- | --- |")
    for arm, seeds in runs.items():
        for seed, run in sorted(seeds.items()):
            r = run["report"]
            lo, hi = wilson(r["solved"], r["scenarios"])
            print(f"| {arm} | {seed} | {100 * r['success_rate']:.2f} % [{100 * lo:.1f}, "
                  f"{100 * hi:.1f}] | {r['mean_reward']:.3f} | {r['neighbour_losses']} | "
                  f"{r['model_id']} |")
    print()
    print("| arm | seeds | mean success | spread (min - max) | mean reward |")
    print("| --- | --- | --- | --- | --- |")
    for arm, seeds in runs.items():
        rates = [s["report"]["success_rate"] for s in seeds.values()]
        rewards = [s["report"]["mean_reward"] for s in seeds.values()]
        print(f"| {arm} | {len(rates)} | {100 * mean(rates):.2f} % | {100 * min(rates):.2f} - "
              f"{100 * max(rates):.2f} % | {mean(rewards):.3f} |")
    print()


def chosen_arm(runs):
    def key(arm):
        seeds = runs[arm].values()
        return (mean([s["report"]["success_rate"] for s in seeds]),
                mean([s["report"]["mean_reward"] for s in seeds]))
    return max(runs, key=key)


def mcnemar_table(runs, chosen):
    print(f"McNemar's exact test, the chosen arm **{chosen}** against each other arm, seed by seed "
          "(b: solved by the chosen arm's run only; c: by the other's only):")
    print()
    print("| arm | seed | b | c | p |")
    print("| --- | --- | --- | --- | --- |")
    for arm, seeds in runs.items():
        if arm == chosen:
            continue
        for seed, run in sorted(seeds.items()):
            mine = runs[chosen].get(seed)
            if mine is None:
                continue
            common = mine["solved"].keys() & run["solved"].keys()
            b = sum(1 for i in common if mine["solved"][i] and not run["solved"][i])
            c = sum(1 for i in common if run["solved"][i] and not mine["solved"][i])
            print(f"| {arm} | {seed} | {b} | {c} | {mcnemar(b, c):.3g} |")
    print()


def curves(folder, runs):
    lines = []
    for arm, seeds in runs.items():
        for seed, run in sorted(seeds.items()):
            path = os.path.join(folder, run["name"], "curves.csv")
            if os.path.exists(path):
                lines.append(f"'{path}' using 1:4 with lines title '{arm} seed {seed}'")
    script = os.path.join(folder, "curves.gp")
    with open(script, "w") as f:
        f.write("set datafile separator ','\nset key outside right\nset xlabel 'training step'\n"
                "set ylabel 'success, last 100 episodes'\nset yrange [0:1]\n"
                "set terminal pngcairo size 1200,600\n"
                f"set output '{os.path.join(folder, 'learning_curves.png')}'\n"
                "plot " + ", \\\n     ".join(lines) + "\n")
    if shutil.which("gnuplot"):
        subprocess.run(["gnuplot", script], check=True)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    runs = load_runs(folder)
    arm_table(runs)
    chosen = chosen_arm(runs)
    print(f"Chosen on validation: **{chosen}**.")
    print()
    mcnemar_table(runs, chosen)
    curves(folder, runs)


if __name__ == "__main__":
    main()
