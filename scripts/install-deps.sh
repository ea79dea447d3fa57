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
  libbz2-dev liblz4-dev  # recording: bz2 and lz4 chunks of ROS 1 bags (our own bag reader)
  tcpdump            # tests: captures written by the real tool
  wireshark-common   # tests: editcap converts captures to pcapng
  clang-14 libclang-rt-14-dev  # libFuzzer targets
  liblcm-dev         # daemon: LCM C/C++ library of the state, status and command messages
  liblcm-bin         # build: lcm-gen generates the message code; lcm-spy, lcm-logger for users
  liblcm-java        # build: lcm.jar to compile the message types jar that lcm-spy decodes with
  libglib2.0-dev     # build: lcm.pc requires glib-2.0, so pkg-config finds LCM only with it
  openjdk-17-jdk-headless  # build: javac and jar for the message types jar
  libyaml-cpp-dev    # daemon: the YAML configuration file
  libspdlog-dev      # daemon: logging
  libsystemd-dev     # daemon: sd_notify (READY, STATUS, WATCHDOG) for the systemd unit
  systemd            # tests: systemd-analyze rates the unit's hardening
  iproute2           # tests: ip netns for the LCM multicast test in a private namespace
  gnuplot-nox        # eval: PNG plots of the estimates against ground truth
  libopencv-core-dev libopencv-imgproc-dev libopencv-dnn-dev libpng-dev  # detect: range images, YOLOv5 (ONNX), PNG
  python3-onnx python3-numpy  # tests: build the tiny ONNX graph of the YOLOv5 plumbing test
  python3-rosbag python3-geometry-msgs python3-nav-msgs python3-sensor-msgs  # tests: bags from ROS's own writer, read back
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
