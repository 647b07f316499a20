#!/usr/bin/env python3
"""The paper's figures 5 and 6 from atc-train runs: average reward and average max Q against the
training steps, one curve per run (each run's curves.csv), one plot per varied parameter.

usage: sensitivity_figures.py REFERENCE_RUN_DIR SENSITIVITY_DIR
"""
import os
import subprocess
import sys

GROUPS = {
    "learning_rate": [("reference", "lr 5e-4"), ("lr-1e-3", "lr 1e-3")],
    "discount": [("gamma-0", "gamma 0"), ("gamma-0.5", "gamma 0.5"), ("gamma-0.9", "gamma 0.9"),
                 ("reference", "gamma 0.99")],
    "p_fail": [("pfail-50", "p_fail -50"), ("reference", "p_fail -100"),
               ("pfail-150", "p_fail -150")],
}


def main():
    reference, sensitivity = sys.argv[1], sys.argv[2]
    script = ["set terminal pngcairo size 900,540", "set datafile separator ','", "set grid",
              "set key bottom right", "set xlabel 'training steps'"]
    for group, runs in GROUPS.items():
        paths = [(reference if name == "reference" else f"{sensitivity}/{name}", label)
                 for name, label in runs]
        paths = [(f"{p}/curves.csv", label) for p, label in paths if os.path.exists(f"{p}/curves.csv")]
        if not paths:
            continue
        for column, what in ((2, "reward"), (3, "max_q")):
            script.append(f"set output '{sensitivity}/{group}_{what}.png'")
            script.append(f"set ylabel 'average {what} (last 100 episodes)'")
            script.append("plot " + ", ".join(
                f"'{p}' using 1:{column} with lines title '{label}'" for p, label in paths))
    subprocess.run(["gnuplot"], input="\n".join(script) + "\n", text=True, check=True)


if __name__ == "__main__":
    main()
