#!/usr/bin/env bash
# Installs every package Augur needs from Debian 12's archive. Idempotent: packages
# already present are left alone, and apt is not even asked when nothing is missing.
# Usage: deploy/install-deps.sh        (as root, or with sudo available)
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev                                   # reasoning/, plant/ linear algebra
  cyclonedds-dev cyclonedds-tools                 # DDS: libddsc, idlc, ddsperf
  libsqlite3-dev sqlite3                          # library-db/
  libprotobuf-dev protobuf-compiler               # idl/*.proto, library exchange files
  libgtest-dev libgmock-dev libbenchmark-dev      # tests/
  libncurses-dev                                  # clients/ console
  libsystemd-dev                                  # sd_notify readiness and watchdog of the service
  systemd                                         # systemd-analyze: the unit's security score (tests/deploy)
  clang-format clang-tidy                         # .ci/check-format, .ci/run-tidy (clang 14)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
