#!/usr/bin/env python3
"""The designed set's figures from an atc-eval --out report: the command mix of the first command
of each solved episode, the altitude and speed values, and the pair's closest approaches (the
paper's figure 7), as PNG (gnuplot) and as the data files beside them.

usage: designed_figures.py EPISODES_JSON OUT_DIR
"""
import collections
import json
import subprocess
import sys


def first_commands(report):
    for e in report["episodes"]:
        if e["solved"] and e["commands"]:
            yield e["commands"][0]


def write_counts(path, counts):
    with open(path, "w") as f:
        for label, n in counts:
            f.write(f'"{label}" {n}\n')


def main():
    report = json.load(open(sys.argv[1]))
    out = sys.argv[2]
    kinds = collections.Counter()
    altitude = collections.Counter()
    speed = collections.Counter()
    for c in first_commands(report):
        k = c["kind"]
        if k in ("climb", "descend"):
            kinds["altitude"] += 1
            altitude[round(c["change"])] += 1
        elif k in ("speed_up", "slow_down"):
            kinds["speed"] += 1
            speed[round(c["change"] / 0.514444)] += 1
        elif k == "direct_to":
            kinds["heading (direct-to)"] += 1
        else:
            kinds["heading (offset)"] += 1
    write_counts(f"{out}/command_mix.dat",
                 [(k, kinds[k]) for k in ("altitude", "heading (offset)", "heading (direct-to)", "speed")])
    write_counts(f"{out}/altitude_values.dat", sorted(altitude.items()))
    write_counts(f"{out}/speed_values.dat", sorted(speed.items()))
    solved = [e for e in report["episodes"] if e["solved"]]
    horizontal = [e["min_h_m"] / 1000 for e in solved if e.get("min_h_m") is not None]
    vertical = [e["min_v_m"] for e in solved if e.get("min_v_m") is not None]
    with open(f"{out}/closest_approach_h_km.dat", "w") as f:
        f.writelines(f"{x}\n" for x in horizontal)
    with open(f"{out}/closest_approach_v_m.dat", "w") as f:
        f.writelines(f"{x}\n" for x in vertical)
    plots = [("command_mix", "command mix (paper: 57 altitude, 27 heading, 16 speed)", kinds),
             ("altitude_values", "altitude changes, m", altitude),
             ("speed_values", "speed changes, kt", speed)]
    script = """
set terminal pngcairo size 800,480
set style fill solid 0.6
set boxwidth 0.6
set grid ytics
set ylabel 'solved scenarios (first command)'
"""
    for name, title, counts in plots:
        if not counts:  # gnuplot cannot plot an empty file
            print(f"designed_figures: no {name} to plot", file=sys.stderr)
            continue
        script += f"""set output '{out}/{name}.png'
set title '{title}'
plot '{out}/{name}.dat' using 0:2:xtic(1) with boxes notitle
"""
    # The paper's figure 7: the pair's closest approach after resolution, horizontal when within
    # 300 m vertically, vertical when within 10 km horizontally.
    for values, name, unit, width in ((horizontal, "h_km", "km", 2.5), (vertical, "v_m", "m", 50)):
        if not values:
            print(f"designed_figures: no closest approach ({name}) to plot", file=sys.stderr)
            continue
        script += f"""set output '{out}/closest_approach_{name}.png'
set title "pair's closest approach after resolution, {unit}"
set xlabel '{unit}'
set ylabel 'solved scenarios'
set boxwidth {width * 0.9}
plot '{out}/closest_approach_{name}.dat' using ({width} * floor($1 / {width}) + {width / 2}):(1) smooth frequency with boxes notitle
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


if __name__ == "__main__":
    main()
