#!/usr/bin/env bash
# Runs every libFuzzer target (tests/fuzz) for a bounded time against its committed seed
# corpus; fails if any target crashes, and says where the input that did is.
#
#   scripts/run_fuzz.sh [SECONDS_PER_TARGET (60)] [TARGET ...]
#   targets: launch_config scenario cdr_decoder message_validators (default: all)
#
# Builds build-fuzz with the fuzz preset (clang, ASan + UBSan, coverage) when a target is
# missing (FOOTFALL_JOBS jobs, 2 by default). New inputs go to out/fuzz/<target>/corpus,
# never into the tree; a crash is written to out/fuzz/<target>/crash-*: fix it, then copy it
# into tests/fuzz/regressions/<target>/ so the normal suite keeps it fixed (test_fuzz_<target>).
#
# The launch-config parser resolves host names (getaddrinfo): the run goes into a private
# network namespace of its own (unshare --net, needs root) so a fuzzed name never leaves the
# machine; where that is impossible the launch_config target is skipped with a message.
# FOOTFALL_FUZZ_SEED: libFuzzer's -seed (0, the default: a new one each run; CI uses 1).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(launch_config scenario cdr_decoder message_validators)
case "$SECONDS_PER_TARGET" in
  ''|*[!0-9]*) echo "run_fuzz: SECONDS_PER_TARGET must be a whole number of seconds, got '$SECONDS_PER_TARGET'" >&2; exit 2 ;;
esac
for t in "${TARGETS[@]}"; do
  [ -d "tests/fuzz/corpus/$t" ] || { echo "run_fuzz: no target '$t' (tests/fuzz/corpus/$t is missing)" >&2; exit 2; }
done

if [ -z "${FOOTFALL_FUZZ_NETNS:-}" ]; then
  if unshare --net true 2>/dev/null; then
    exec env FOOTFALL_FUZZ_NETNS=1 unshare --net -- bash -c 'ip link set lo up 2>/dev/null; exec "$0" "$@"' "$0" "$SECONDS_PER_TARGET" "${TARGETS[@]}"
  fi
  echo "run_fuzz: cannot make a private network namespace (not root?): the launch_config target is skipped" >&2
  FOOTFALL_FUZZ_NETNS=none
fi

BUILD_DIR=${FOOTFALL_FUZZ_BUILD_DIR:-build-fuzz}
need_build=0
for t in "${TARGETS[@]}"; do [ -x "$BUILD_DIR/bin/fuzz_$t" ] || need_build=1; done
if [ $need_build -eq 1 ] || [ "${FOOTFALL_FUZZ_REBUILD:-0}" = 1 ]; then
  command -v clang++ >/dev/null || { echo "run_fuzz: clang++ is missing (scripts/install_deps.sh installs it)" >&2; exit 1; }
  [ -f "$BUILD_DIR/CMakeCache.txt" ] || cmake --preset fuzz -B "$BUILD_DIR" >/dev/null
  cmake --build "$BUILD_DIR" -j "${FOOTFALL_JOBS:-2}" --target $(printf 'fuzz_%s ' "${TARGETS[@]}")
fi

export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$PWD/tests/sanitizers/ubsan.supp"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
failed=()
for t in "${TARGETS[@]}"; do
  if [ "$t" = launch_config ] && [ "$FOOTFALL_FUZZ_NETNS" = none ]; then
    echo "run_fuzz: launch_config skipped (no private network namespace)"
    continue
  fi
  out="out/fuzz/$t"
  mkdir -p "$out/corpus"
  echo "run_fuzz: $t for ${SECONDS_PER_TARGET} s"
  # -timeout: one input taking 10 s is a hang; -rss_limit_mb: the machine has 24 GiB and
  # other work; -max_len: the seeds' size class (images and maps are a few kB).
  if "$BUILD_DIR/bin/fuzz_$t" "$out/corpus" "tests/fuzz/corpus/$t" \
      -max_total_time="$SECONDS_PER_TARGET" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
      -seed="${FOOTFALL_FUZZ_SEED:-0}" -artifact_prefix="$out/" -print_final_stats=1 > "$out/log.txt" 2>&1; then
    echo "run_fuzz: $t clean: $(grep -E '^stat::number_of_executed_units' "$out/log.txt" | awk '{print $2}') inputs, $(find "$out/corpus" -type f | wc -l) new in the corpus"
  else
    failed+=("$t")
    echo "run_fuzz: $t FAILED; the input: $(ls "$out"/crash-* "$out"/leak-* "$out"/timeout-* "$out"/oom-* 2>/dev/null | head -1); log: $out/log.txt"
    grep -E "ERROR|SUMMARY|fuzz:" "$out/log.txt" | head -5
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "run_fuzz: ${#failed[@]} target(s) failed: ${failed[*]}"
  exit 1
fi
echo "run_fuzz: ${#TARGETS[@]} target(s) run, none failed"
