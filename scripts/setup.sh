#!/usr/bin/env bash
# Sets up mien on Debian 12: installs the Debian packages it needs (apt-get, through
# sudo when not root; nothing is downloaded from anywhere else) and builds into build/.
# Safe to run again: it installs only what is missing and rebuilds incrementally.
#   scripts/setup.sh            install + build (Release)
#   MIEN_BUILD_DIR=dir ...      build elsewhere
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config          # toolchain
  libeigen3-dev nlohmann-json3-dev libglm-dev libstb-dev # core: solver, JSON, geometry, PNG writing
  libjpeg62-turbo-dev libpng-dev                        # core: reading every JPEG and PNG
  libglfw3-dev libimgui-dev libosmesa6-dev libgl-dev python3-glad  # GL, window, UI, loader
  libgl1-mesa-dri libglx-mesa0                          # llvmpipe for windows without a GPU
  libdlib-dev libdlib-data                              # automatic landmarks (dlib 68-point model)
  libjpeg-dev libblas-dev liblapack-dev                 # dlib's CMake config links these by path
  doctest-dev libbenchmark-dev                          # tests and benchmarks
  clang libclang-rt-14-dev                              # fuzzing (libFuzzer; .ci/run step 3)
  ffmpeg                                                # GIF and MP4 (mien animate, the app's animation export)
  xvfb xauth xdotool imagemagick                        # the GUI test (virtual display, clicks, screenshots)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "mien setup: installing ${#missing[@]} Debian package(s): ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

build=${MIEN_BUILD_DIR:-build}
# A unity build (CMake compiles each target's files in batches of 8 as one translation
# unit): the headers every file includes are parsed once a batch, and a cold build takes
# about half the compiler time (measured: README.md, "Quick start"). For editing the code
# configure a build directory of your own without it: one changed file then rebuilds alone.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON
cmake --build "$build"
echo "mien setup: built $build/mien"
