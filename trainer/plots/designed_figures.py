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
    with open(f"{out}/closest_approach.dat", "w") as f:
        for e in report["episodes"]:
            if e["solved"]:
                h = e.get("min_h_m")
                v = e.get("min_v_m")
                f.write(f'{h / 1000 if h is not None else "NaN"} {v if v is not None else "NaN"}\n')
    script = f"""
set terminal pngcairo size 800,480
set style fill solid 0.6
set boxwidth 0.6
set grid ytics
set ylabel 'solved scenarios (first command)'
set output '{out}/command_mix.png'
set title 'command mix (paper: 57 altitude, 27 heading, 16 speed)'
plot '{out}/command_mix.dat' using 0:2:xtic(1) with boxes notitle
set output '{out}/altitude_values.png'
set title 'altitude changes, m'
plot '{out}/altitude_values.dat' using 0:2:xtic(1) with boxes notitle
set output '{out}/speed_values.png'
set title 'speed changes, kt'
plot '{out}/speed_values.dat' using 0:2:xtic(1) with boxes notitle
set output '{out}/closest_approach.png'
set title "pair's closest approach after resolution (paper's figure 7)"
set xlabel 'horizontal, km (when within 300 m vertically)'
set ylabel 'vertical, m (when within 10 km horizontally)'
set multiplot layout 1,2
set title 'horizontal'
set xlabel 'km'
set ylabel 'scenarios'
binwidth = 2.5
set boxwidth binwidth * 0.9
bin(x) = binwidth * floor(x / binwidth) + binwidth / 2
plot '{out}/closest_approach.dat' using (bin($1)):(1) smooth frequency with boxes notitle
set title 'vertical'
set xlabel 'm'
binwidth = 50
set boxwidth binwidth * 0.9
plot '{out}/closest_approach.dat' using (bin($2)):(1) smooth frequency with boxes notitle
unset multiplot
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


if __name__ == "__main__":
    main()
