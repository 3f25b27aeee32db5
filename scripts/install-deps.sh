#!/usr/bin/env bash
# Installs the Debian 12 packages rslam needs. Idempotent: when everything is present it only runs
# one dpkg query and returns. Needs root (or sudo) only when something is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake ccache pkg-config git
  libeigen3-dev libyaml-cpp-dev libboost-dev libboost-filesystem-dev
  libceres-dev libpcl-dev libopencv-dev libembree-dev libnanoflann-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
  librosbag-storage-dev libsensor-msgs-dev libroscpp-core-dev librcpputils-dev librcutils-dev
  libament-index-cpp-dev python3-rosbag
  libsqlite3-dev libzstd-dev liblz4-dev  # source.ros2bag: rosbag2 .db3, MCAP zstd / lz4 chunks
  python3-matplotlib python3-scipy  # figures; the KS distances of scripts/compare_ti_profile.py, fit_ti_profile.py
  clang-14 libclang-rt-14-dev  # make fuzz: libFuzzer + ASan/UBSan runtimes (fuzz/)
  clang-format-14  # make check-format (scripts/check-format.sh, .clang-format)
  slurm-wlm munge  # rslam bench --executor slurm; its test starts a one-node cluster (tests/framework)
  chromium  # the loop-review report's browser test loads report.html headless (tests/report)
  libwebsocketpp-dev libasio-dev  # rslam run --serve: the Foxglove WebSocket live stream (nlohmann-json3-dev above)
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install-deps: not root and no sudo; install as root: apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
