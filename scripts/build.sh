#!/usr/bin/env bash
# Configures and builds Footfall into ./build (Release), installing missing packages first.
# Extra arguments go to cmake's configure step (for example -DFOOTFALL_WITH_MAPPING=OFF).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
BUILD_DIR=${FOOTFALL_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
# Two cores, and PCL-heavy translation units want about 1 GiB each: two jobs.
cmake --build "$BUILD_DIR" -j "${FOOTFALL_JOBS:-2}"
