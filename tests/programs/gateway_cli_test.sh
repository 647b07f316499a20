#!/bin/sh
# atc-gateway on the command line: --help, --version, usage errors with one line on stderr, and
# `bench --json`'s figures (every key, nothing refused in its own feed).
set -u
gateway_bin="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
program="$gateway_bin"
. "$(dirname "$0")/usage_checks.sh"

"$gateway_bin" --help > "$dir/help.out" 2>&1 || fail "--help exited $?"
for flag in --domain --profile --rate --fast --sbs-timezone --min-interval --max-velocity-age \
            --alt-quantum --wait-readers --instance --feed-timeout --edition --sensor \
            --max-data-age --pcap-port --multicast-if --date --emit --emit-sac-sic --json \
            --log-level bench; do
  grep -q -- "$flag" "$dir/help.out" || fail "--help does not mention $flag"
done
"$gateway_bin" --version > "$dir/version.out" 2>&1 || fail "--version exited $?"
grep -q "atc-gateway" "$dir/version.out" || fail "--version does not name the program"

expect_usage_error "no source" "SOURCE is required"
expect_usage_error "emit and a source" "takes no SOURCE" --emit asterix+udp://127.0.0.1:8600 pcap:x
expect_usage_error "emit elsewhere" "--emit" --emit sbs+tcp://127.0.0.1:8600
expect_usage_error "bad emit sac/sic" "--emit-sac-sic" --emit asterix+udp://127.0.0.1:8600 \
  --emit-sac-sic 300/1
expect_usage_error "unknown source" "not a source" ftp://x
expect_usage_error "opensky not yet" "not read yet" opensky:x.csv
expect_usage_error "bad edition" "--edition" --edition 21 pcap:x
expect_usage_error "bad sensor" "--sensor" --sensor 25/12 pcap:x
expect_usage_error "bad date" "--date" --date 24/12/2026 pcap:x
expect_usage_error "missing capture" "cannot open" pcap:"$dir/none.pcap"
expect_usage_error "bad port" "PORT 1 to 65535" sbs+tcp://host:0
expect_usage_error "rate and fast" "excludes" --rate 2 --fast sbs:x
expect_usage_error "negative interval" "min-interval" --min-interval -1 sbs:x
expect_usage_error "missing file" "cannot open" sbs:"$dir/none.csv"
expect_usage_error "unknown zone" "Nowhere/Land" --sbs-timezone Nowhere/Land sbs:"$dir/none.csv"

"$gateway_bin" bench --repeats 1 --json > "$dir/bench.out" 2> "$dir/bench.err" || fail "bench exited $?"
python3 - "$dir/bench.out" << 'PY' || fail "bench --json: $(cat "$dir/bench.out")"
import json, sys
j = json.loads(open(sys.argv[1]).read().splitlines()[-1])
for key in ("sbs_lines", "sbs_samples", "sbs_rejected", "sbs_lines_per_s", "asterix021_records",
            "asterix021_samples", "asterix021_rejected", "asterix021_records_per_s",
            "fuse_reports", "fuse_published", "fuse_reports_per_s", "repeats"):
    assert key in j, key
assert j["sbs_rejected"] == 0 and j["sbs_samples"] > 0 and j["sbs_lines_per_s"] > 0, j
assert j["asterix021_rejected"] == 0 and j["asterix021_samples"] == j["asterix021_records"], j
assert j["fuse_published"] == j["fuse_reports"] // 3, j  # the ADS-B station's, each newer
PY

[ "$failures" -eq 0 ] || exit 1
echo "ok: atc-gateway's command line"
