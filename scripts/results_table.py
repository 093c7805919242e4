#!/usr/bin/env python3
"""Turns scripts/evaluate.sh's rows (group, name, report dir, command, seconds) into
docs/results.md: one table row per run of `footfall scenario`, numbers from its report.json."""
import datetime
import json
import os
import platform
import sys


def fmt(stats, key="median"):
    if not stats or stats.get("n", 0) == 0:
        return "-"
    return f"{stats[key]:.1f}"


def main(rows_file):
    print("# Results\n")
    print(f"Written by `scripts/evaluate.sh` on {datetime.date.today()} ({platform.node()}, "
          f"{os.cpu_count()} cores). Each row is one `footfall scenario` command; its report is "
          "in the folder named. Latencies in ms, median (p99); revisions per step is the median "
          "over trials of unsolicited plan revisions / steps.\n")
    print("| group | row | success | outcomes other than success | rev/step | mapping | request to plan "
          "| terrain change to swing | command | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for line in open(rows_file):
        group, name, rdir, cmd, secs = line.rstrip("\n").split("\t")
        path = os.path.join(rdir, "report.json")
        if not os.path.exists(path):
            print(f"| {group} | {name} | no report (see {rdir}.log) | | | | | | `{cmd}` | {secs} |")
            continue
        rep = json.load(open(path))
        runs = rep.get("runs", [])
        bad = {}
        for r in runs:
            if r["outcome"] != "success":
                bad[r["outcome"]] = bad.get(r["outcome"], 0) + 1
        other = ", ".join(f"{k} {v}" for k, v in sorted(bad.items())) or "none"
        lat = rep.get("latency_ms", {})
        swing = lat.get("terrain_change_to_regenerated_swing", {})
        swing_txt = "-" if not swing or swing.get("n", 0) == 0 else f"{fmt(swing)} ({fmt(swing, 'p99')})"
        upd = lat.get("footstep_update", {})
        upd_txt = "-" if not upd or upd.get("n", 0) == 0 else f"{fmt(upd)} ({fmt(upd, 'p99')})"
        rps = rep.get("revisions_per_step", {})
        print(f"| {group} | {name} | {rep.get('successes', 0)} / {len(runs)} | {other} | "
              f"{rps.get('median', 0):.2f} | {fmt(lat.get('mapping'))} | {upd_txt} | {swing_txt} | `{cmd}` | {secs} |")


if __name__ == "__main__":
    main(sys.argv[1])
