#!/usr/bin/env python3
"""A full-length game at 5 ms per call (86,400 frames: an hour of game time, 3,600 planner calls
a side), MCTSCD against hold on a mirror where holding defends well enough for the game to last
(destination-mirror: most such games go to the limit): how many calls exceeded twice the
budget, the latency percentiles, and whether memory grew (peak RSS of the long game against a
10-minute one).

Usage: bench/long_game.py [STARALGO] [SCENARIO]
"""
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


def game(sa, scenario, frames, log):
    start = json.load(open(scenario)).get("frame", 0)
    proc = subprocess.Popen([sa, "match", "--scenario", scenario, "--a", "mctscd", "--b", "hold", "--games", "1", "--budget-ms", "5",
                             "--frame-limit", str(start + frames), "--log", log, "--quiet", "--json"], stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)  # this game's own peak RSS (KiB), not the largest child's so far
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise SystemExit(f"long_game: staralgo match exited {proc.returncode}")
    with open(log) as f:
        return json.loads(f.readline()), usage.ru_maxrss


def main() -> int:
    sa = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build/release/src/cli/staralgo")
    scenario = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "data/scenarios/destination-mirror.json")
    tmp = tempfile.mkdtemp(prefix="staralgo-long-")
    short, rss_short = game(sa, scenario, 14400, os.path.join(tmp, "short.jsonl"))
    long, rss_long = game(sa, scenario, 86400, os.path.join(tmp, "long.jsonl"))
    print(f"| game | frames | calls (A, B) | p50 / p99 / p99.9 / max ms (A) | calls > 2x budget (A, B) | peak RSS |")
    print("|---|---|---|---|---|---|")
    for name, g, rss in (("10 minutes", short, rss_short), ("60 minutes", long, rss_long)):
        a, b = g["a_latency_ms"], g["b_latency_ms"]
        print(f"| {name} | {g['frames']} | {a['calls']}, {b['calls']} | {a['p50']:.2f} / {a['p99']:.2f} / {a['p999']:.2f} / {a['max']:.2f} | "
              f"{a['over_twice_budget']}, {b['over_twice_budget']} | {rss / 1024:.1f} MiB |")
    print(f"memory: the 60-minute game peaked at {rss_long / max(rss_short, 1):.2f}x the 10-minute game's RSS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
