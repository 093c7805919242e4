#!/usr/bin/env bash
# Runs every row of the README's results table and writes docs/results.md with the numbers,
# the settings and the command of each row. Takes about an hour on a 2-core machine; CI does
# not run it. Run as root for the two-network-namespace rows (otherwise they run on
# loopback and say so).
#
#   scripts/evaluate.sh            # everything
#   TRIALS=5 scripts/evaluate.sh   # fewer trials per row (a smoke run)
#   ROWS="lockstep freerun" scripts/evaluate.sh   # some groups only
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${FOOTFALL_BUILD_DIR:-build}
[ -x "$BUILD_DIR/bin/footfall" ] || scripts/build.sh
FOOTFALL="$BUILD_DIR/bin/footfall"
TRIALS=${TRIALS:-20}
ROWS=${ROWS:-"lockstep freerun twohost server families"}
OUT=${OUT:-out/evaluate}
mkdir -p "$OUT"
ROWS_FILE="$OUT/rows.tsv"
: > "$ROWS_FILE"

# row GROUP NAME DIR ARGS...: runs `footfall scenario ARGS --report DIR`, records the row.
row() {
  local group=$1 name=$2 dir=$3
  shift 3
  local cmd="$FOOTFALL scenario $* --report $dir"
  echo "== $group / $name: $cmd"
  local t0=$SECONDS
  $cmd > "$dir.log" 2>&1 || true  # a trial that fails is a result, not an error
  printf '%s\t%s\t%s\t%s\t%s\n' "$group" "$name" "$dir" "$cmd" "$((SECONDS - t0))" >> "$ROWS_FILE"
  tail -1 "$dir.log"
}

S=launch_configs/scenarios
for g in $ROWS; do
  case $g in
    lockstep)
      for s in flat stepping_stones moving_stone narrow_path; do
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
      # docs/scenarios.md documents each family and its ranges.
      for f in staggered rotated_line touching sparse kinked_beam moving mixed; do
        n=10; [ "$f" = mixed ] && n=50
        "$FOOTFALL" scenario generate --family "$f" --seed 1 --count "$n" --out "$OUT/courses_$f" > /dev/null
        row families "$f (lock step)" "$OUT/families_$f" "$OUT/courses_$f --trials 1"
        [ "$f" = mixed ] && row families "$f (free-running)" "$OUT/families_${f}_rt" "$OUT/courses_$f --trials 1 --realtime"
      done ;;
    *) echo "unknown row group '$g' (lockstep freerun twohost server families)" >&2; exit 2 ;;
  esac
done

python3 scripts/results_table.py "$ROWS_FILE" > docs/results.md
echo "wrote docs/results.md"
