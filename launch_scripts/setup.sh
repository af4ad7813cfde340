#!/usr/bin/env bash
# Installs the Debian packages asm needs (only the missing ones), then configures and builds the
# catkin workspace (repository root = source space) in Release into build/, devel space build/devel.
# Re-running it on a built tree is incremental. Usage: ./launch_scripts/setup.sh [--no-build]
set -euo pipefail
# pyenv's python3 ahead of /usr/bin has no ROS modules and breaks catkin (PLATFORM.md gotcha 1).
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

packages=(build-essential cmake ros-base-dev python3-rostest librostest-dev rosbash
  libtf2-ros-dev python3-tf2-ros libactionlib-dev python3-actionlib libompl-dev libfcl-dev
  libbullet-dev libeigen3-dev liblcm-dev liblcm-bin libstd-srvs-dev libgtest-dev libyaml-cpp-dev
  libvisualization-msgs-dev python3-yaml clang-format
  libgeometry-msgs-dev python3-visualization-msgs libactionlib-msgs-dev python3-actionlib-msgs
  libros-rosgraph-msgs-dev python3-rosgraph-msgs python3-rosbag python3-rospkg python3-rosnode)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: not root and no sudo: cannot install ${missing[*]}" >&2; exit 1; }
    sudo_cmd=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  # Only refresh the lists when they have never been fetched or an install fails on stale lists.
  if [ -z "$(ls -A /var/lib/apt/lists 2>/dev/null | grep -v -e lock -e partial)" ]; then
    "${sudo_cmd[@]}" apt-get update -q
  fi
  if ! "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"; then
    "${sudo_cmd[@]}" apt-get update -q
    "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
fi

[ "${1:-}" = "--no-build" ] && exit 0

# Without this directory catkin caches an empty PYTHONPATH (PLATFORM.md gotcha 3).
mkdir -p build/devel/lib/python3/dist-packages
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 \
    -DCATKIN_DEVEL_PREFIX="$root/build/devel" -DCATKIN_ENABLE_TESTING=ON > build/configure.log 2>&1 \
    || { cat build/configure.log >&2; echo "setup: configure failed (log: build/configure.log)" >&2;
         rm -f build/CMakeCache.txt; exit 1; }
fi
if ! make -C build -j"$(nproc)" --no-print-directory > build/make.log 2>&1; then
  grep -E -B2 -A8 'error|Error' build/make.log | head -n 80 >&2
  echo "setup: build failed (log: build/make.log)" >&2
  exit 1
fi
if grep -q 'warning:' build/make.log; then
  grep -A4 'warning:' build/make.log | head -n 40
  echo "setup: the build has warnings (log: build/make.log)"
fi
echo "setup: built in build/ (source build/devel/setup.bash)"
