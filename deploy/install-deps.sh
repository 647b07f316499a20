#!/bin/sh
# Installs every Debian 12 package the project needs to build, test and run; does nothing when all are present.
set -eu

packages="build-essential cmake make pkg-config git ca-certificates \
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools default-jre-headless \
  libsundials-dev libeigen3-dev \
  libgtest-dev libgmock-dev googletest libbenchmark-dev \
  cyclonedds-dev cyclonedds-tools \
  libcli11-dev libspdlog-dev libfmt-dev libtomlplusplus-dev nlohmann-json3-dev \
  libhowardhinnant-date-dev tzdata dump1090-mutability tshark libsqlite3-dev sqlite3 zlib1g-dev \
  gnuplot-nox python3 clang-format clang-tidy clang libclang-rt-14-dev procps chromium"

missing=""
for p in $packages; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
[ -z "$missing" ] && exit 0

echo "install-deps: installing:$missing" >&2
if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
$sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing
