#!/usr/bin/env bash
# Runs every row of the README's results table and writes docs/results.md with the numbers,
# the settings and the command of each row. Takes about an hour and a half on a 2-core
# machine; CI does not run it. Run as root for the two-network-namespace rows and the faults
# (otherwise the two-host rows run on loopback and say so, and the faults are skipped).
#
#   scripts/evaluate.sh            # everything
#   TRIALS=5 scripts/evaluate.sh   # fewer trials per row (a smoke run)
#   ROWS="lockstep freerun" scripts/evaluate.sh   # some groups only: the other groups'
#                                  # rows of an earlier run in the same OUT are kept
#
# Environment: FOOTFALL_BUILD_DIR (default build), OUT (default out/evaluate), TRIALS
# (default 20), FOOTFALL_EVAL_COMMIT (what the build was made from; default the tree's HEAD).
# FOOTFALL_RESULTS_NOTE: a paragraph docs/results.md prints above the table (how the run was made).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${FOOTFALL_BUILD_DIR:-build}
[ -x "$BUILD_DIR/bin/footfall" ] || scripts/build.sh
FOOTFALL="$BUILD_DIR/bin/footfall"
TRIALS=${TRIALS:-20}
# Free-running groups first, lock-step ones last: lock step does not depend on load.
ROWS=${ROWS:-"freerun twohost server faults lockstep families stops"}
OUT=${OUT:-out/evaluate}
COMMIT=${FOOTFALL_EVAL_COMMIT:-$(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD 2>/dev/null || echo +changes)}
mkdir -p "$OUT"

load() { cut -d' ' -f1 /proc/loadavg; }

# record GROUP NAME DIR CMD SECONDS LOAD0 KIND: one line of the group's rows file.
record() {
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$4" "$5" "$6" "$(load)" "$COMMIT" "$7" >> "$ROWS_FILE"
}

# row GROUP NAME DIR ARGS...: runs `footfall scenario ARGS --report DIR`, records the row.
row() {
  local group=$1 name=$2 dir=$3
  shift 3
  local cmd="$FOOTFALL scenario $* --report $dir"
  echo "== $group / $name: $cmd"
  local t0=$SECONDS l0
  l0=$(load)
  $cmd > "$dir.log" 2>&1 || true  # a trial that fails is a result, not an error
  record "$group" "$name" "$dir" "$cmd" "$((SECONDS - t0))" "$l0" scenario
  tail -1 "$dir.log"
}

# fault_rows: the two-host fault tests (tests/system/test_two_host_faults.cpp) on the
# stepping stones, TRIALS runs each; one row per fault, from gtest's per-test verdicts.
fault_rows() {
  local bin="$BUILD_DIR/bin/test_system_two_host_faults" log="$OUT/faults.log"
  local cmd="FOOTFALL_FAULT_COURSE=stepping_stones FOOTFALL_BINARY=$FOOTFALL $bin --gtest_repeat=$TRIALS"
  echo "== faults: $cmd"
  local t0=$SECONDS l0
  l0=$(load)
  FOOTFALL_FAULT_COURSE=stepping_stones FOOTFALL_BINARY=$FOOTFALL "$bin" --gtest_repeat="$TRIALS" > "$log" 2>&1 || true
  for t in $("$bin" --gtest_list_tests | sed -n 's/^  \([A-Za-z]*\).*/\1/p'); do
    record faults "$t" "$log" "$cmd" "$((SECONDS - t0))" "$l0" gtest
  done
  grep -c '^\[       OK \]' "$log" | sed 's/^/passed runs: /'
}

# stop_rows: the walking controller told to stop after D m on the stepping stones, lock
# step, 8 seeds a distance: it must stand (the time limit reached with no fall or misstep)
# where it stopped, not walk on to the goal. One row per distance.
stop_rows() {
  for d in 0.6 0.9 1.2 1.55 1.85 2.15; do
    local course="$OUT/stop_course_$d.yaml" tl
    tl=$(python3 -c "print(round($d / 0.3 + 9, 1))")  # the walk there at 0.3 m/s and 9 s more
    sed "s/^time_limit_s: .*/time_limit_s: $tl/" "$S/stepping_stones.yaml" > "$course"
    local cmd="$FOOTFALL scenario $course --trials 8 --param walking_controller.stop_after_distance_m=$d --report $OUT/stop_$d"
    echo "== stops / $d m: $cmd"
    local t0=$SECONDS l0
    l0=$(load)
    $cmd > "$OUT/stop_$d.log" 2>&1 || true
    record stops "stop after $d m" "$OUT/stop_$d" "$cmd" "$((SECONDS - t0))" "$l0" stop
  done
}

S=launch_configs/scenarios
for g in $ROWS; do
  ROWS_FILE="$OUT/rows_$g.tsv"
  : > "$ROWS_FILE"
  case $g in
    lockstep)
      for s in flat stepping_stones moving_stone narrow_path turn_flat bend_stones; do
        row lockstep "$s" "$OUT/lockstep_$s" "$S/$s.yaml --trials $TRIALS"
      done ;;
    freerun)
      for s in stepping_stones moving_stone narrow_path; do
        row freerun "$s" "$OUT/freerun_$s" "$S/$s.yaml --trials $TRIALS --realtime"
      done ;;
    twohost)
      for s in stepping_stones moving_stone narrow_path; do
        row twohost "$s" "$OUT/twohost_$s" "$S/$s.yaml --trials $TRIALS --two-host"
      done ;;
    server)
      row server stepping_stones "$OUT/server_stepping_stones" "$S/stepping_stones.yaml --trials $TRIALS --two-host --discovery server" ;;
    families)
      # docs/scenarios.md documents each family and its ranges. 10 courses a family, 50 of
      # the mixed one, 20 of `fast` (the 0.4 m/s row); one trial a course.
      for f in staggered rotated_line touching sparse kinked_beam moving fast mixed; do
        n=10; [ "$f" = mixed ] && n=50; [ "$f" = fast ] && n=20
        "$FOOTFALL" scenario generate --family "$f" --seed 1 --count "$n" --out "$OUT/courses_$f" > /dev/null
        row families "$f (lock step)" "$OUT/families_$f" "$OUT/courses_$f --trials 1"
        [ "$f" = mixed ] && row families "$f (free-running)" "$OUT/families_${f}_rt" "$OUT/courses_$f --trials 1 --realtime"
      done ;;
    faults) fault_rows ;;
    stops) stop_rows ;;
    *) echo "unknown row group '$g' (lockstep freerun twohost server families faults stops)" >&2; exit 2 ;;
  esac
done

rows=()
for g in lockstep freerun twohost server families faults stops; do
  [ -s "$OUT/rows_$g.tsv" ] && rows+=("$OUT/rows_$g.tsv")
done
python3 scripts/results_table.py "${rows[@]}" > docs/results.md
echo "wrote docs/results.md"
