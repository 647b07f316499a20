#!/bin/sh
# atc-gateway on the command line: --help, --version, usage errors with one line on stderr, its
# configuration file (the shipped one is --default-config's; errors name the file, line and key),
# and `bench --json`'s figures (every key, nothing refused in its own feed). Arguments: the
# program, the source tree.
set -u
gateway_bin="$1"
source_dir="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
program="$gateway_bin"
. "$(dirname "$0")/usage_checks.sh"

"$gateway_bin" --help > "$dir/help.out" 2>&1 || fail "--help exited $?"
for flag in --domain --profile --rate --fast --sbs-timezone --min-interval --max-velocity-age \
            --alt-quantum --wait-readers --instance --feed-timeout --edition --sensor --system \
            --max-data-age --pcap-port --multicast-if --date --emit --emit-sac-sic --json \
            --log-level --config --default-config bench; do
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
expect_usage_error "missing opensky file" "cannot open" opensky:"$dir/none.json"
expect_usage_error "opensky with no file" "names no file" opensky:
expect_usage_error "bad edition" "--edition" --edition 21 pcap:x
expect_usage_error "bad sensor" "--sensor" --sensor 25/12 pcap:x
expect_usage_error "bad system" "--system" --system 25/4=47.5 pcap:x
expect_usage_error "system at a pole" "--system" --system 25/4=90,14 pcap:x
expect_usage_error "bad date" "--date" --date 24/12/2026 pcap:x
expect_usage_error "missing capture" "cannot open" pcap:"$dir/none.pcap"
expect_usage_error "bad port" "PORT 1 to 65535" sbs+tcp://host:0
expect_usage_error "rate and fast" "excludes" --rate 2 --fast sbs:x
expect_usage_error "negative interval" "min-interval" --min-interval -1 sbs:x
expect_usage_error "missing file" "cannot open" sbs:"$dir/none.csv"
expect_usage_error "unknown zone" "Nowhere/Land" --sbs-timezone Nowhere/Land sbs:"$dir/none.csv"

"$gateway_bin" --default-config > "$dir/default.toml" || fail "--default-config exited $?"
cmp -s "$dir/default.toml" "$source_dir/deploy/config/gateway.toml" ||
  fail "deploy/config/gateway.toml is not --default-config's (regenerate it: atc-gateway --default-config > deploy/config/gateway.toml)"
"$gateway_bin" --config "$source_dir/deploy/config/gateway.toml" > "$dir/u.out" 2> "$dir/u.err"
[ $? -eq 2 ] && grep -q "SOURCE is required" "$dir/u.err" ||
  fail "the shipped configuration (no source) is not read cleanly: $(cat "$dir/u.err")"

# config NAME WORD TEXT: a configuration file TEXT is refused, exit 2, naming WORD.
config() {
  printf '%b' "$3" > "$dir/$1.toml"
  expect_usage_error "config $1" "$2" --config "$dir/$1.toml"
}
config unknown_key "$dir/unknown_key.toml:2: gateway.min_interval" \
  '[gateway]\nmin_interval = 1\n'
config out_of_range "$dir/out_of_range.toml:2: gateway.fusion_window_s = 0" \
  '[gateway]\nfusion_window_s = 0\n'
config not_array "$dir/not_array.toml:1: source" 'source = 5\n'
config no_uri "source\[0\]: uri is required" '[[source]]\ngroup = "a"\n'
config bad_uri "$dir/bad_uri.toml:2: source\[0\].uri: .*not a source" '[[source]]\nuri = "ftp://x"\n'
config bad_zone "$dir/bad_zone.toml:3: source\[0\].timezone" \
  '[[source]]\nuri = "sbs:x"\ntimezone = "Nowhere/Land"\n'
config bad_edition "source\[0\].editions.cat062: \"1.15\" is not a known edition" \
  '[[source]]\nuri = "pcap:x"\n[source.editions]\ncat062 = "1.15"\n'
config unknown_source_key "$dir/unknown_source_key.toml:3: source\[0\].zone" \
  '[[source]]\nuri = "sbs:x"\nzone = "UTC"\n'
config no_sic "source\[0\].sensor\[0\]: sac and sic are required" \
  '[[source]]\nuri = "pcap:x"\n[[source.sensor]]\nsac = 25\nlat_deg = 45\n'
config bad_sensor "$dir/bad_sensor.toml:5: source\[0\].sensor\[0\].lat_deg = 123" \
  '[[source]]\nuri = "pcap:x"\n[[source.sensor]]\nsac = 25\nlat_deg = 123\n'
config system_pole "$dir/system_pole.toml:5: source\[0\].system\[0\].lat_deg: a pole" \
  '[[source]]\nuri = "pcap:x"\n[[source.system]]\nsac = 25\nlat_deg = 90\nsic = 4\n'
config no_system_sic "source\[0\].system\[0\]: sac and sic are required" \
  '[[source]]\nuri = "pcap:x"\n[[source.system]]\nsac = 25\nlat_deg = 47.5\n'
printf '[[source]]\nuri = "pcap:x"\n' > "$dir/with_source.toml"
expect_usage_error "emit and a configured source" "takes no SOURCE" --config "$dir/with_source.toml" \
  --emit asterix+udp://127.0.0.1:8600
expect_usage_error "missing configuration" "not a readable configuration file" --config "$dir/none.toml"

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
