#!/bin/sh
# The main job: atc-loop flies three plausible conflict scenarios on a private loopback domain,
# with atc-sim flying, atc-advisor advising with the shipped model and atc-controller clearing
# the verified advice, paced by the service (as fast as it allows, never ahead of it), and flies
# the same scenarios without advice in process. Shown as a controller would read it
# (deploy/demo_display.py: one line per conflict, advisory change and clearance), then a summary
# with the losses of separation flown, classed against the flight without advice.
set -eu
cd "$(dirname "$0")/.."
bin=build/bin
domain=${ATC_DOMAIN:-$(( ($$ % 100) + 120 ))}
export ATC_DDS_PROFILES="$PWD/deploy/dds"
tmp=$(mktemp -d)
pids=""
trap 'kill $pids 2> /dev/null || true; rm -rf "$tmp"' EXIT

mkfifo "$tmp/display"
python3 deploy/demo_display.py "$tmp/loop.json" < "$tmp/display" &
display=$!
exec 3> "$tmp/display"
for topic in atm/conflicts atm/advisories atm/clearances; do
  "$bin/atc-echo" "$topic" --domain "$domain" --profile local >&3 &
  pids="$pids $!"
done
exec 3>&-
if ! "$bin/atc-loop" --generate 3 --seed 42 --plausible --domain "$domain" --json \
    > "$tmp/loop.json" 2> "$tmp/loop.err"; then
  tail -n 5 "$tmp/loop.err" >&2
  exit 1
fi
sleep 1
kill $pids 2> /dev/null || true
pids=""
wait "$display" || true
