#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages CrawlerLab needs (skipping those already
# installed), then configures and builds into ./build (or $BUILD_DIR).
# Safe to run again: it only installs what is missing and rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

# Each is used; README.md ("What the build needs") says what for.
packages=(
  build-essential cmake ninja-build pkg-config ccache
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-serialport-dev qt6-svg-dev qt6-l10n-tools
  qt6-tools-dev qt6-translations-l10n
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
  zlib1g-dev  # zlib's crc32(), the reference the CRC-32 frame check is tested against
  gcc-avr avr-libc binutils-avr simavr libsimavr-dev libelf-dev
  python3
  help2man                                  # the manual pages, from each program's --help
  dpkg-dev file lintian appstream desktop-file-utils  # the Debian package and its checks
  avrdude                                   # crawlerlab-cli robot flash and its test
  xvfb xauth openbox x11-utils              # a real X screen with a window manager (xprop) for the GUI tests
  python3-dev pybind11-dev python3-numpy python3-pytest  # the crawlerlab Python module and the python plugin
  clang-14 libclang-rt-14-dev  # the libFuzzer targets (scripts/fuzz.sh)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} packages are installed"
fi

build_dir=${BUILD_DIR:-build}
# ccache (installed above) makes a second build, or one in a second folder, take seconds for what did not change.
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# Warnings are errors (cmake/Warnings.cmake): this is the build the tests run on, with the one compiler that
# Debian 12 ships, so a new warning fails the test command. CRAWLERLAB_WERROR=OFF turns it off.
# The prefix is Debian's, so that the libdir is the multiarch one and the build can be packaged
# (packaging/debian_package.cmake); the tests install into folders of their own, never into /usr.
# Debian's python3, for which the packages above install numpy and pytest: not another python3 earlier in PATH
# (pyenv, a virtual environment without them).
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" "${launcher[@]}" \
      -DCMAKE_INSTALL_PREFIX=/usr -DCRAWLERLAB_WERROR="${CRAWLERLAB_WERROR:-ON}" \
      -DPython3_EXECUTABLE=/usr/bin/python3 ${CMAKE_ARGS:-}
cmake --build "$build_dir" -j "$(nproc)"
