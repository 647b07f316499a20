#!/bin/sh
# The main job: atc-sim flies generated conflict scenarios faster than real time on a private
# loopback domain, atc-advisor advises with the shipped model, atc-controller clears the
# verified advice; shown as a controller would read it (deploy/demo_display.py: one line per
# conflict and advisory change; atc-controller's lines are the clearances), then a summary.
set -eu
cd "$(dirname "$0")/.."
bin=build/bin
domain=${ATC_DOMAIN:-$(( ($$ % 100) + 120 ))}
export ATC_DDS_PROFILES="$PWD/deploy/dds"
tmp=$(mktemp -d)
pids=""
trap 'kill $pids 2> /dev/null || true; rm -rf "$tmp"' EXIT

"$bin/atc-advisor" --domain "$domain" --profile local --log-level warn &
pids="$pids $!"
"$bin/atc-controller" --domain "$domain" --profile local --delay 5 &
pids="$pids $!"
mkfifo "$tmp/display"
python3 deploy/demo_display.py < "$tmp/display" &
display=$!
exec 3> "$tmp/display"
"$bin/atc-echo" atm/conflicts --domain "$domain" --profile local >&3 &
pids="$pids $!"
"$bin/atc-echo" atm/advisories --domain "$domain" --profile local >&3 &
pids="$pids $!"
exec 3>&-
sleep 2
"$bin/atc-sim" run --generate 3 --seed 42 --rate 30 --domain "$domain" --profile local 2> "$tmp/sim.err"
tail -n 1 "$tmp/sim.err"
sleep 2
kill $pids 2> /dev/null || true
pids=""
wait "$display" || true
