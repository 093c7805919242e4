#!/usr/bin/env python3
"""Turns scripts/evaluate.sh's rows files into docs/results.md: one table row per run of
`footfall scenario` (numbers from its report.json) or per fault test (verdicts from gtest's
log). A row's columns: group, name, report dir or log, command, seconds, load average at the
start and at the end, commit, kind (scenario or gtest)."""
import datetime
import json
import os
import platform
import re
import statistics
import sys


def fmt(stats, key="median"):
    if not stats or stats.get("n", 0) == 0:
        return "-"
    return f"{stats[key]:.1f}"


def latency(lat, key):
    s = lat.get(key, {})
    return "-" if not s or s.get("n", 0) == 0 else f"{fmt(s)} ({fmt(s, 'p99')})"


def stop_row(group, name, rdir, cmd, secs, loads, commit):
    """A stop's success is standing where it stopped: the time limit reached, no fall."""
    path = os.path.join(rdir, "report.json")
    if not os.path.exists(path):
        return f"| {group} | {name} | no report (see {rdir}.log) | | | | | | | {commit} | {loads} | `{cmd}` | {secs} |"
    runs = json.load(open(path)).get("runs", [])
    stood = sum(r["outcome"] == "timeout" for r in runs)
    bad = {}
    for r in runs:
        if r["outcome"] != "timeout":
            key = "walked on to the goal" if r["outcome"] == "success" else r["outcome"]
            bad.setdefault(key, []).append(str(r.get("seed")))
    other = ", ".join(f"{k}: seed {' '.join(v)}" for k, v in sorted(bad.items())) or "none"
    return f"| {group} | {name} | stood {stood} / {len(runs)} | {other} | | | | | | {commit} | {loads} | `{cmd}` | {secs} |"


def scenario_row(group, name, rdir, cmd, secs, loads, commit):
    path = os.path.join(rdir, "report.json")
    if not os.path.exists(path):
        return f"| {group} | {name} | no report (see {rdir}.log) | | | | | | | {commit} | {loads} | `{cmd}` | {secs} |"
    rep = json.load(open(path))
    runs = rep.get("runs", [])
    bad = {}
    for r in runs:
        if r["outcome"] != "success":
            bad[r["outcome"]] = bad.get(r["outcome"], 0) + 1
    other = ", ".join(f"{k} {v}" for k, v in sorted(bad.items())) or "none"
    lat = rep.get("latency_ms", {})
    rps = rep.get("revisions_per_step", {})
    speeds = [r["speed_from_first_step_mps"] for r in runs
              if r["outcome"] == "success" and r.get("speed_from_first_step_mps", 0) > 0]
    speed = f"{statistics.median(speeds):.3f}" if speeds else "-"
    return (f"| {group} | {name} | {rep.get('successes', 0)} / {len(runs)} | {other} | {rps.get('median', 0):.2f} | "
            f"{fmt(lat.get('mapping'))} | {latency(lat, 'footstep_update')} | "
            f"{latency(lat, 'terrain_change_to_regenerated_swing')} | {speed} | {commit} | {loads} | `{cmd}` | {secs} |")


# What each fault test prints of what the robot did ("[fault] ..." lines), as (label, regex
# of one number, unit): the table shows each one's range over the runs.
FAULT_FIGURES = {
    "VisionHostKilledMidWalkRobotStandsThenWalksOnWhenItReturns": [
        ("standing after", r"vision host SIGKILL at step \d+: standing, planner lost, after ([\d.]+) s", " s"),
        ("more steps", r"after [\d.]+ s and (\d+) more steps", ""),
        ("first step after the restart", r"vision host restarted: first step after ([\d.]+) s", " s")],
    "LinkCutForTwoSecondsRobotStandsThenWalksOn": [
        ("steps during the cut", r"link cut 2 s at step \d+: (\d+) steps during the cut", "")],
    "MotionHostRestartedUnderARunningVisionHostWalksTheCourseAgain": [
        ("second step after the restart", r"motion host SIGKILL and restart: second step ([\d.]+) s", " s")],
    "ForgedRevisionsFromAnotherWriterAreRefusedAndTheRobotCrosses": [
        ("refused as foreign a run", r"replayed out of order: (\d+) refused as foreign", "")],
}


def figures(name, text):
    out = []
    for label, rx, unit in FAULT_FIGURES.get(name, []):
        vals = [float(v) for v in re.findall(rx, text)]
        if vals:
            lo, hi = min(vals), max(vals)
            f = (lambda v: f"{v:.2f}") if unit else (lambda v: f"{v:.0f}")
            out.append(f"{label} {f(lo)}{'' if lo == hi else '-' + f(hi)}{unit}")
    return "; ".join(out)


def gtest_row(group, name, log, cmd, secs, loads, commit):
    text = open(log).read() if os.path.exists(log) else ""
    ok = len(re.findall(r"^\[       OK \] \w+\." + name + r" ", text, re.M))
    failed = len(re.findall(r"^\[  FAILED  \] \w+\." + name + r" \(", text, re.M))
    skipped = len(re.findall(r"^\[  SKIPPED \] \w+\." + name + r" ", text, re.M))
    other = f"failed {failed}" if failed else "none"
    if skipped:
        other += f", skipped {skipped}"
    did = figures(name, text)
    if did:
        other += f" ({did})"
    return (f"| {group} | {name} | {ok} / {ok + failed} | {other} | | | | | | {commit} | {loads} | `{cmd}` (log {log}) | {secs} |")


def main(rows_files):
    print("# Results\n")
    print(f"Written by `scripts/evaluate.sh` on {datetime.date.today()} ({platform.node()}, "
          f"{os.cpu_count()} cores); do not edit by hand (the history of earlier measurements is in "
          "`docs/results_history.md`). Each scenario row is one `footfall scenario` command, its report in "
          "the folder named; each faults row is one test of `test_system_two_host_faults` run the "
          "number of times shown, in two network namespaces on the stepping stones; each stops row is the "
          "controller told to stop after that distance on the stepping stones (success: it stands there "
          "until the time limit, no fall, no misstep, not walking on to the goal). Latencies in ms, "
          "median (p99) over the row's trials: mapping compute per frame, footstep request to plan "
          "received by the controller, terrain change to the regenerated swing. Revisions per step: "
          "median over trials of unsolicited plan revisions / steps. Speed: median over successful "
          "trials, m/s from the first touchdown to the finish. Load: the 1-minute load average at the "
          "row's start and end (lock step does not depend on it; free-running does).\n")
    note = os.environ.get("FOOTFALL_RESULTS_NOTE", "")
    if note:
        print(note + "\n")
    print("| group | row | success | outcomes other than success | rev/step | mapping | request to plan "
          "| terrain change to swing | speed | commit | load | command | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for rows_file in rows_files:
        for line in open(rows_file):
            group, name, rdir, cmd, secs, l0, l1, commit, kind = line.rstrip("\n").split("\t")
            loads = f"{l0}-{l1}"
            if kind == "gtest":
                print(gtest_row(group, name, rdir, cmd, secs, loads, commit))
            elif kind == "stop":
                print(stop_row(group, name, rdir, cmd, secs, loads, commit))
            else:
                print(scenario_row(group, name, rdir, cmd, secs, loads, commit))


if __name__ == "__main__":
    main(sys.argv[1:])
