#!/usr/bin/env bash
# Installs every build and test dependency of uavtrack from Debian 12's archive.
# Idempotent; run as root. Packages already present are left alone.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache
  libeigen3-dev      # core: linear algebra
  libboost-dev       # core: Boost.Math (Brent); driver: Asio, CRC; daemon: Lockfree
  libcli11-dev       # uavtrack command line
  catch2             # tests (v2.13)
  libnanoflann-dev   # bench: KD-tree of the reference implementation
  libpcap-dev        # replay and record of captures
  tcpdump            # tests: captures written by the real tool
  wireshark-common   # tests: editcap converts captures to pcapng
  clang-14 libclang-rt-14-dev  # libFuzzer targets
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}; run as root to install them" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: installed ${missing[*]}"
