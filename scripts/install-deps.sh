#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs every Debian 12 package MARCO Navigator needs to build, test and run.
# Idempotent: packages already installed are skipped, and nothing runs when all are there.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev clang-format clang-tidy lld jq
  # MRPT 2.5 (its -dev packages pull in Eigen, nanoflann, OpenCV and friends)
  libmrpt-math-dev libmrpt-poses-dev libmrpt-config-dev libmrpt-io-dev libmrpt-serialization-dev
  libmrpt-img-dev libmrpt-obs-dev libmrpt-maps-dev libmrpt-kinematics-dev libmrpt-nav-dev
  libmrpt-comms-dev libmrpt-hwdrivers-dev libmrpt-gui-dev libmrpt-opengl-dev libmrpt-slam-dev
  mrpt-common mrpt-apps
  # other libraries
  libeigen3-dev libopencv-dev libwxgtk3.2-dev libgtest-dev libgmock-dev liblua5.4-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  zlib1g-dev libboost-dev nlohmann-json3-dev libtclap-dev
  # offscreen OpenGL for the simulated camera (MRPT's CFBORender on EGL, Mesa's software driver)
  libegl1 libgl1-mesa-dri
  # GUI tests in a real X server
  xvfb xauth xdotool x11-utils imagemagick
  # ROS 1 for marco-ros-bridge (optional at build time: without these it is not built) and its
  # tests: roscpp, tf2 and the common messages, the master, rostopic, rosbag and roslaunch
  libroscpp-dev libtf2-ros-dev libtf2-msgs-dev libnav-msgs-dev libsensor-msgs-dev
  libgeometry-msgs-dev libdiagnostic-msgs-dev libstd-msgs-dev ros-core
  python3-nav-msgs python3-sensor-msgs python3-geometry-msgs python3-std-msgs
  python3-diagnostic-msgs python3-tf2-msgs
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed."
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO=sudo
  else
    echo "install-deps: installing packages needs root. Run as root, or: sudo $0" >&2
    exit 1
  fi
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done."
