#!/usr/bin/env python3
"""Prints the markdown table of docs/results.md from the match JSON that scripts/results.sh writes.

Usage: scripts/results_table.py OUT_DIR
"""
import glob
import json
import os
import sys


def main() -> int:
    folder = sys.argv[1] if len(sys.argv) > 1 else "build/results"
    print("| match | A | B | budget A / B | games | A wins | B wins | draws | score A (95% CI) | Elo A-B | A it/call |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for path in sorted(glob.glob(os.path.join(folder, "*.json"))):
        try:
            with open(path) as f:
                d = json.load(f)
        except (OSError, ValueError):
            print(f"results_table: {path}: not a finished match, skipped", file=sys.stderr)
            continue
        name = os.path.basename(path)[:-5]
        b_ms = d["budget_b_ms"] if d["budget_b_ms"] >= 0 else d["budget_ms"]
        budget = f"{d['budget_ms']:g} / {b_ms:g} ms" if b_ms > 0 else f"{d['budget_ms']:g} ms / 1 iteration"
        lo, hi = d["ci95"]
        print(f"| {name} | {d['a']} | {d['b']} | {budget} | {d['games']} | {d['a_wins']} | {d['b_wins']} | {d['draws']} | "
              f"{d['score_a']:.3f} ({lo:.3f}–{hi:.3f}) | {d['elo']:+.0f} | {d['a_iterations_per_call']:.0f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
