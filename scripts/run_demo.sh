#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default graph in one process.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
BUILD_DIR=${FOOTFALL_BUILD_DIR:-build}
exec "$BUILD_DIR/bin/footfall" run launch_configs/default.yaml "$@"
