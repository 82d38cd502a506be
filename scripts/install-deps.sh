#!/usr/bin/env bash
# Installs every Debian package LION-C++ needs to build, test and run.
# Idempotent: when everything is installed it only checks (a second or two).
# Works as root on a fresh Debian 12 machine; waits for the dpkg lock instead of failing.
set -euo pipefail

PKGS=(
  build-essential cmake pkg-config git
  libeigen3-dev libceres-dev libtbb-dev libnanoflann-dev libembree-dev
  libyaml-cpp-dev libspdlog-dev libfmt-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev
  libtf2-msgs-dev libdiagnostic-msgs-dev libroscpp-dev libstd-msgs-dev catkin
  ros-core python3-rosbag rosbash librosbag-dev
  python3-rostopic python3-nav-msgs python3-geometry-msgs python3-diagnostic-msgs python3-sensor-msgs python3-tf2-msgs
  libbz2-dev libroslz4-dev libzstd-dev liblz4-dev libsqlite3-dev zlib1g-dev clang-14 libclang-rt-14-dev
  chromium
)

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
APT_OPTS=(-y -q -o DPkg::Lock::Timeout=600 -o Dpkg::Use-Pty=0 --no-install-recommends)
# An apt list older than a day (or none) is refreshed first.
if [ -z "$(find /var/lib/apt/lists -maxdepth 1 -name '*Packages*' -mmin -1440 2>/dev/null | head -n1)" ]; then
  $SUDO apt-get -o DPkg::Lock::Timeout=600 update -q
fi
if ! $SUDO apt-get install "${APT_OPTS[@]}" "${missing[@]}"; then
  echo "install-deps: install failed; refreshing package lists and retrying" >&2
  $SUDO apt-get -o DPkg::Lock::Timeout=600 update -q
  $SUDO apt-get install "${APT_OPTS[@]}" "${missing[@]}"
fi
echo "install-deps: done"
