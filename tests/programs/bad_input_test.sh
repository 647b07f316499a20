#!/bin/sh
# atc-sim on bad input: exit code 2 and one line naming the file, the line and the key.
set -u
sim="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0

good='{"id":"s1","aircraft":[{"callsign":"CCA1234","type":"A320","lat_deg":30.1,"lon_deg":114.2,"alt_m":8900,"tas_mps":230,"heading_deg":87.0,"route":[{"name":"P1","lat_deg":30.0,"lon_deg":113.0},{"name":"P2","lat_deg":30.2,"lon_deg":116.0}],"active_waypoint":1}]}'

# expect NAME CONTENT_OF_LINE_2 EXPECTED_TEXT: line 1 is good, line 2 is bad.
expect() {
  printf '%s\n%s\n' "$good" "$2" > "$dir/$1.jsonl"
  "$sim" detect --scenarios "$dir/$1.jsonl" > /dev/null 2> "$dir/$1.err"
  code=$?
  if [ "$code" -ne 2 ]; then
    echo "FAIL $1: exit code $code, expected 2"; failures=$((failures + 1)); return
  fi
  if [ "$(wc -l < "$dir/$1.err")" -ne 1 ] || ! grep -qF "$1.jsonl:2: $3" "$dir/$1.err"; then
    echo "FAIL $1: stderr does not name line 2 and '$3':"; cat "$dir/$1.err"; failures=$((failures + 1)); return
  fi
  echo "ok   $1: $(cat "$dir/$1.err")"
}

expect malformed '{"id":"s2","aircraft":[' ''
expect unknown_type "$(echo "$good" | sed 's/"s1"/"s2"/; s/"A320"/"ZZ99"/')" 'aircraft[0].type'
expect latitude "$(echo "$good" | sed 's/"s1"/"s2"/; s/"lat_deg":30.1/"lat_deg":123/')" 'aircraft[0].lat_deg'
expect nan "$(echo "$good" | sed 's/"s1"/"s2"/; s/"alt_m":8900/"alt_m":NaN/')" 'aircraft[0].alt_m'

# A wrong option is a usage error too.
"$sim" detect --scenarios "$dir/malformed.jsonl" --method telepathy > /dev/null 2>&1
[ $? -eq 2 ] || { echo "FAIL --method telepathy: exit code not 2"; failures=$((failures + 1)); }
"$sim" detect > /dev/null 2>&1
[ $? -eq 2 ] || { echo "FAIL missing --scenarios: exit code not 2"; failures=$((failures + 1)); }

[ "$failures" -eq 0 ]
