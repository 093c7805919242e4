#!/bin/bash
# `footfall scenario generate` and a folder run, on the built tool (CTest scenario_cli_*).
#   scenario_cli_test.sh TOOL OUT generate   files, determinism, unknown family
#   scenario_cli_test.sh TOOL OUT run        one kinked-beam course in lock step, folder input
set -u
tool=$1 out=$2 what=$3
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$out" && mkdir -p "$out" || fail "cannot make $out"

if [ "$what" = generate ]; then
  "$tool" generate --family sparse --seed 4 --count 2 --out "$out/a" > "$out/a.txt" || fail "generate exited $?"
  "$tool" generate --family sparse --seed 4 --count 2 --out "$out/b" > /dev/null || fail "second generate exited $?"
  [ "$(cd "$out/a" && ls)" = "$(printf 'course_sparse_4.yaml\ncourse_sparse_5.yaml')" ] || fail "files: $(ls "$out/a")"
  grep -qx "$out/a/course_sparse_4.yaml" "$out/a.txt" || fail "generate did not print the paths: $(cat "$out/a.txt")"
  cmp -s "$out/a/course_sparse_4.yaml" "$out/b/course_sparse_4.yaml" || fail "same seed, different text"
  cmp -s "$out/a/course_sparse_4.yaml" "$out/a/course_sparse_5.yaml" && fail "different seeds, same text"
  head -1 "$out/a/course_sparse_5.yaml" | grep -q "^# Course family 'sparse', seed 5:" || fail "header: $(head -1 "$out/a/course_sparse_5.yaml")"
  grep -q '^name: course_sparse_5$' "$out/a/course_sparse_5.yaml" || fail "name line"
  "$tool" generate --family lava --seed 1 --out "$out/c" 2> "$out/err.txt"
  rc=$?
  [ $rc -eq 2 ] || fail "unknown family exited $rc, not 2"
  grep -q "unknown course family 'lava' (families: staggered, rotated_line, touching, sparse, kinked_beam, moving, fast, mixed)" \
    "$out/err.txt" || fail "unknown family message: $(cat "$out/err.txt")"
  [ -e "$out/c" ] && fail "an unknown family wrote a folder"
  # A folder with a bad file is refused before anything runs (exit 2, file:line named).
  mkdir -p "$out/bad" && cp "$out/a/course_sparse_4.yaml" "$out/bad/" && printf 'name: x\nrobot: {start: [0, 0, 0]}\ngoal: {x: 1, y: 0, radius: 0}\n' > "$out/bad/z.yaml"
  "$tool" "$out/bad" > "$out/bad.txt" 2>&1
  rc=$?
  [ $rc -eq 2 ] || fail "a bad file in the folder exited $rc, not 2"
  grep -q "z.yaml:3:28: key 'goal.radius': must be > 0 m" "$out/bad.txt" || fail "bad file message: $(cat "$out/bad.txt")"
  grep -q "course_sparse_4:" "$out/bad.txt" && fail "a course ran before the bad file was found"
  echo PASS
  exit 0
fi

# run: one course, folder input, lock step (about 12 s of simulated walking).
"$tool" generate --family kinked_beam --seed 2 --count 1 --out "$out/courses" > /dev/null || fail "generate exited $?"
"$tool" "$out/courses" --report "$out/report" > "$out/run.txt" 2> "$out/progress.txt"
rc=$?
cat "$out/run.txt"
grep -q "^course_kinked_beam_2: 1 of 1 | success (pelvis within 0.3 m of the goal" "$out/run.txt" || fail "course line"
grep -q "^total: 1 of 1 courses succeeded in every trial; 1 of 1 trials succeeded (success 1)$" "$out/run.txt" || fail "total line"
[ $rc -eq 0 ] || fail "exit status $rc"
grep -q '"courses"' "$out/report/report.json" || fail "report has no courses"
grep -q '"scenario": "course_kinked_beam_2"' "$out/report/report.json" || fail "report does not name the course"
[ -s "$out/report/trial_2_footsteps.png" ] || fail "no footsteps picture"
echo PASS
