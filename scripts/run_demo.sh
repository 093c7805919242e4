#!/usr/bin/env bash
# The main job: installs what is missing, builds, and walks the default scenario (the
# paper's first experiment: 3 m of stepping stones at 0.3 m/s) with the whole graph in one
# process: simulated depth camera and VIO -> terrain mapper -> footstep planner -> walking
# controller -> MuJoCo biped. Writes out/demo/report.json, pictures and a video of the trial
# (trial_1.mp4, docs/watching.md), and every
# component's log lines to out/demo/log.txt; the terminal shows one progress line and one
# result line per trial, and warnings (--log-level info shows the rest).
# Extra arguments go to `footfall scenario` (for example --trials 20).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
BUILD_DIR=${FOOTFALL_BUILD_DIR:-build}
SCENARIO=${FOOTFALL_SCENARIO:-launch_configs/scenarios/stepping_stones.yaml}
exec "$BUILD_DIR/bin/footfall" scenario "$SCENARIO" --report out/demo --video "$@"
