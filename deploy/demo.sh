#!/bin/sh
# The main job until the advisory service exists: atc-sim flies generated conflict scenarios
# faster than real time on a private loopback domain and atc-echo prints the tracks it publishes.
set -eu
cd "$(dirname "$0")/.."
bin=build/bin
domain=${ATC_DOMAIN:-$(( ($$ % 100) + 120 ))}
export ATC_DDS_PROFILES="$PWD/deploy/dds"

"$bin/atc-echo" atm/tracks --domain "$domain" --profile local --duration 8 &
echo_pid=$!
sleep 1
"$bin/atc-sim" run --generate 2 --seed 42 --rate 30 --duration 60 --domain "$domain" --profile local
wait "$echo_pid" || true
