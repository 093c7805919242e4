#!/usr/bin/env bash
# The test command: installs what is missing, builds, runs every test with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
BUILD_DIR=${FOOTFALL_BUILD_DIR:-build}
cd "$BUILD_DIR"
ctest --output-on-failure --timeout 300 -j 2 "$@"
