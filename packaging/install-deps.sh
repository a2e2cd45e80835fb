#!/usr/bin/env bash
# Installs exactly the Debian bookworm packages that the build, the tests and the app need.
# Idempotent: when every package is present it only checks (dpkg -s) and returns in well under a second.
set -euo pipefail

PACKAGES=(
  # toolchain
  g++ cmake make pkg-config
  # clang and its sanitizer runtimes: the ASan stage's compiler (scripts/test)
  clang libclang-rt-14-dev
  # faster builds: Ninja for new build directories (scripts/build), lld as the linker (cmake/InfosearchLinker.cmake)
  ninja-build lld
  # Qt 6: Widgets, Gui, Test, Concurrent, Network (qt6-base-dev), Charts, Svg, OpenGL
  qt6-base-dev qt6-charts-dev qt6-svg-dev libqt6opengl6-dev
  # math and data
  libeigen3-dev nlohmann-json3-dev
  # physics and software rendering (OSMesa without Qt Gui, Mesa EGL surfaceless with it); libqhull-dev
  # because the mujoco CMake config names its include directory
  libmujoco-dev libqhull-dev libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev
  # vision
  libopencv-core-dev libopencv-imgproc-dev libopencv-calib3d-dev
  # camera frames: PNG and JPEG (hardware/src/png_codec.cpp, image_decoder.cpp)
  libpng-dev libjpeg-dev
  # robot link; python3 runs the protocol client written from docs/robot-protocol.md (tests/hardware)
  libasio-dev python3
  # ROS 1 (docs/ros.md): infosearch-ros-bridge's roscpp and standard messages; the tests' rosmaster, roslaunch,
  # rostopic and the rospy fake robot; rosbag for --bag; image_transport for the camera
  ros-core libroscpp-dev libstd-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev libimage-transport-dev
  python3-rospy python3-std-msgs python3-sensor-msgs python3-geometry-msgs python3-rosbag
  # GUI checks and screenshots; xdotool sends real X key and mouse events to the window (tests/app/test_gui_xcb.cpp)
  xvfb xauth imagemagick xdotool
  # the Debian package: dpkg-shlibdeps for cpack -G DEB
  dpkg-dev
  # sweeps on Slurm: the test cluster of scripts/slurm-cluster (sbatch, squeue, slurmctld, slurmd, munged)
  slurm-wlm munge
)

# One dpkg-query for all packages keeps the already-installed case fast.
missing() {
  local p out=() installed
  installed=$(dpkg-query -W -f='${Package} ${db:Status-Status}\n' "${PACKAGES[@]}" 2>/dev/null \
    | awk '$2 == "installed" {print $1}')
  for p in "${PACKAGES[@]}"; do
    grep -qxF "$p" <<<"$installed" || out+=("$p")
  done
  echo "${out[@]:-}"
}

todo=$(missing)
if [ -n "$todo" ]; then
  echo "install-deps: installing: $todo"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  # Without a service manager (containers, CI) the munge and slurm packages would start their daemons from
  # their init scripts during the install; scripts/slurm-cluster starts its own, so forbid that for this install.
  if [ ! -d /run/systemd/system ] && [ ! -e /usr/sbin/policy-rc.d ]; then
    printf '#!/bin/sh\nexit 101\n' | $SUDO tee /usr/sbin/policy-rc.d >/dev/null
    $SUDO chmod 0755 /usr/sbin/policy-rc.d
    trap '$SUDO rm -f /usr/sbin/policy-rc.d' EXIT
  fi
  # Package lists may be absent on a fresh image; refresh them once if the first install attempt cannot resolve.
  # shellcheck disable=SC2086
  if ! $SUDO apt-get install -y --no-install-recommends $todo; then
    $SUDO apt-get update
    $SUDO apt-get install -y --no-install-recommends $todo
  fi
fi

still=""
for p in "${PACKAGES[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || still+=" $p"; done
if [ -n "$still" ]; then
  echo "install-deps: these packages are still not installed: $still" >&2
  exit 1
fi
echo "install-deps: all ${#PACKAGES[@]} packages present"
