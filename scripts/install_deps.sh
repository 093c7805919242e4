#!/usr/bin/env bash
# Installs the Debian 12 packages Footfall builds and tests with, when any is missing.
# Run as root (CI is root); as another user it prints what to install and fails.
set -euo pipefail

PACKAGES=(
  cmake ninja-build pkg-config g++ git
  fastddsgen libfastrtps-dev libfastcdr-dev fastdds-tools   # DDS, IDL compiler, discovery server
  libeigen3-dev libpcl-dev liboctomap-dev libopencv-dev libmujoco-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev
  cyclonedds-dev cyclonedds-tools   # a second DDS vendor: proves the graph is inspectable
  iproute2                          # network namespaces for the two-host test
  faketime                          # a host with a skewed clock, for the clock-offset test
  libzstd-dev liblz4-dev            # bag chunk compression (optional at CMake time)
  clang libclang-rt-14-dev          # libFuzzer: the fuzz preset and scripts/run_fuzz.sh (CI runs it)
  dpkg-dev                          # dpkg-shlibdeps: the .deb's Depends (cpack, its test)
  libboost-dev                      # Boost.Beast (header-only): the Foxglove WebSocket bridge
  libegl-dev libegl-mesa0 libgl1-mesa-dri   # `footfall scenario --video`: MuJoCo renders offscreen
                                            # through EGL on Mesa's software rasteriser (no display)
  openssl                           # scripts/make_security_keys.sh: DDS Security keys (its tests)
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
echo "install_deps: missing: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "install_deps: run as root (or: sudo apt-get install ${missing[*]})" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install_deps: installed ${#missing[@]} packages"
