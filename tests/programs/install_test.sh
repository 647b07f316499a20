#!/bin/sh
# `cmake --install` into a staging root (DESTDIR): every program runs from there; the installed
# configuration names the installed model and checks out; the installed atc-advisor finds the
# installed DDS profiles by itself and starts and stops cleanly on the test's own domain over
# loopback; atc-gateway reads its installed configuration; both systemd units pass
# `systemd-analyze verify` in the staging root (their ExecStart there) and restart on failure but
# not on exit 2, the programs' configuration error.
# Arguments: build dir, then the install's bin, data (atc), configuration (atc) and unit
# directories as CMake set them, then the DDS domain.
set -u
build="$1"
bin="$2"
data="$3"
sysconf="$4"
units="$5"
domain="$6"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
root="$dir/root"

DESTDIR="$root" cmake --install "$build" > "$dir/install.log" 2>&1 ||
  { echo "FAIL cmake --install: $(tail -5 "$dir/install.log")"; exit 1; }

for program in atc-advisor atc-controller atc-echo atc-gateway atc-latency atc-loop atc-sim atc-train \
               atc-eval atc-label; do
  "$root$bin/$program" --version > /dev/null 2>&1 || fail "$program --version from $root$bin"
done

config="$root$sysconf/advisor.toml"
model="$root$data/models/atc-dqn.bin"
grep -q "^path = \"$data/models/atc-dqn.bin\"$" "$config" ||
  fail "the installed configuration does not name the installed model: $(grep '^path' "$config")"
for f in "$model" "$root$data/dds/local.xml" "$root$data/dds/local-udp.xml" \
         "$root$data/dds/local-shm.xml" \
         "$root$sysconf/atc-advisor.env"; do
  [ -f "$f" ] || fail "not installed: $f"
done
[ -n "$(find "$root" -path '*/doc/atc/examples/advisor-europe.toml')" ] ||
  fail "not installed: doc/atc/examples/advisor-europe.toml"
# The installed configuration and model check out, and the profile is found from the program's
# place (no ATC_DDS_PROFILES). The model id: the first 12 hex digits of the file's SHA-256.
model_id=$(sha256sum "$model" | cut -c1-12)
(cd "$dir" && env -u ATC_DDS_PROFILES "$root$bin/atc-advisor" --check-config --config "$config" \
  --model "$model") > "$dir/check.json" 2> "$dir/check.err" ||
  fail "--check-config: $(cat "$dir/check.err")"
grep -q "\"model_id\": *\"$model_id\"" "$dir/check.json" ||
  fail "--check-config does not report the installed model $model_id: $(cat "$dir/check.json")"
grep -q "\"profile_file\": *\"$root$data/dds/local.xml\"" "$dir/check.json" ||
  fail "the installed atc-advisor does not find the installed profile: $(cat "$dir/check.json")"

# The installed service on its own: profiles found from its place (no ATC_DDS_PROFILES).
(cd "$dir" && exec env -u ATC_DDS_PROFILES "$root$bin/atc-advisor" --config "$config" \
  --model "$model" --domain "$domain" --profile local --log-level info 2> "$dir/run.err") &
pid=$!  # the service itself: the subshell and env exec it
i=0
until grep -q "running on domain $domain" "$dir/run.err" || [ "$i" -ge 100 ]; do
  sleep 0.1
  i=$((i + 1))
done
grep -q "running on domain $domain, profile local, model $model_id" "$dir/run.err" ||
  fail "the installed atc-advisor did not start: $(cat "$dir/run.err")"
kill -TERM "$pid" 2> /dev/null
wait "$pid"
code=$?
[ "$code" -eq 0 ] || fail "the installed atc-advisor exited $code on SIGTERM: $(cat "$dir/run.err")"

# The installed gateway reads its installed configuration (which names no source yet).
"$root$bin/atc-gateway" --config "$root$sysconf/gateway.toml" > "$dir/gateway.out" 2> "$dir/gateway.err"
[ $? -eq 2 ] && grep -q "SOURCE is required" "$dir/gateway.err" ||
  fail "the installed gateway.toml: $(cat "$dir/gateway.err")"
[ -f "$root$sysconf/atc-gateway.env" ] || fail "no $sysconf/atc-gateway.env"

for program in advisor gateway; do
  unit="$root$units/atc-$program.service"
  grep -q "^ExecStart=$bin/atc-$program --config $sysconf/$program.toml$" "$unit" ||
    fail "atc-$program ExecStart: $(grep '^ExecStart' "$unit")"
  grep -q "^EnvironmentFile=-$sysconf/atc-$program.env$" "$unit" ||
    fail "atc-$program EnvironmentFile: $(grep '^EnvironmentFile' "$unit")"
  grep -q "^Restart=on-failure$" "$unit" || fail "atc-$program's unit does not restart on failure"
  grep -q "^RestartPreventExitStatus=2$" "$unit" || fail "atc-$program's unit restarts after exit 2"
done
# The recorder's unit: a new recording in its state directory at each start.
unit="$root$units/atc-record.service"
grep -q "^ExecStart=$bin/atc-record --out-dir \${STATE_DIRECTORY}$" "$unit" ||
  fail "atc-record ExecStart: $(grep '^ExecStart' "$unit")"
grep -q "^StateDirectory=atc/recordings$" "$unit" || fail "atc-record's unit has no state directory"
grep -q "^EnvironmentFile=-$sysconf/atc-record.env$" "$unit" || fail "atc-record EnvironmentFile"
[ -f "$root$sysconf/atc-record.env" ] || fail "no $sysconf/atc-record.env"
# What the unit runs: a new recording in the directory, named by its UTC start time.
mkdir -p "$dir/recordings"
"$root$bin/atc-record" --out-dir "$dir/recordings" --duration 1 --domain "$domain" \
  > "$dir/record.out" 2> "$dir/record.err" || fail "atc-record --out-dir: $(cat "$dir/record.err")"
ls "$dir/recordings" | grep -Eq '^atc-[0-9]{8}T[0-9]{6}Z\.db$' ||
  fail "atc-record --out-dir made $(ls "$dir/recordings")"
if command -v systemd-analyze > /dev/null 2>&1 && [ -f /lib/systemd/system/sysinit.target ]; then
  # verify resolves the units' dependencies (multi-user.target, ...) in the root.
  mkdir -p "$root/lib/systemd"
  cp -r /lib/systemd/system "$root/lib/systemd/"
  for program in advisor gateway record; do
    unit="$root$units/atc-$program.service"
    systemd-analyze verify --root="$root" "$unit" > "$dir/verify.out" 2>&1 ||
      fail "systemd-analyze verify atc-$program: $(cat "$dir/verify.out")"
    [ -s "$dir/verify.out" ] && fail "systemd-analyze verify atc-$program warns: $(cat "$dir/verify.out")"
  done
else
  echo "SKIP systemd-analyze verify: no systemd-analyze or /lib/systemd/system on this machine"
fi

[ "$failures" -eq 0 ] || exit 1
echo "install: all checks passed"
