#!/usr/bin/env python3
"""Draws docs/results.svg from the match JSON that scripts/results.sh writes: one row per
pairing, the score of A with its Wilson 95 % interval, and the issue's target where it has one.

Usage: scripts/results_plot.py OUT_DIR [SVG_FILE]
"""
import glob
import json
import os
import sys

from results_table import wilson  # the same formula as match_stats.cpp

# What each pairing must reach (docs/results.md, the plan-quality issue).
TARGETS = {"mctscd-hold-5ms": 0.65, "mctscd-attack-5ms": 0.65, "mctscd-simret-5ms": 0.65, "mctscd-random-5ms": 0.95,
           "mctscd-negamax-5ms": 0.60, "negamax-hold-5ms": 0.55, "negamax-attack-5ms": 0.55, "negamax-simret-5ms": 0.55,
           "mctscd-1it-5ms": 0.70, "mctscd4x-mctscd-5ms": 0.60}
LABELS = {"mctscd-1it-5ms": "mctscd 5 ms vs itself at 1 iteration", "mctscd4x-mctscd-5ms": "mctscd 20 ms vs itself at 5 ms"}


def main() -> int:
    folder = sys.argv[1] if len(sys.argv) > 1 else "build/results"
    out = sys.argv[2] if len(sys.argv) > 2 else "docs/results.svg"
    rows = []
    for path in sorted(glob.glob(os.path.join(folder, "*.json"))):
        try:
            with open(path) as f:
                d = json.load(f)
        except (OSError, ValueError):
            continue
        name = os.path.basename(path)[:-5]
        lo, hi = wilson(d["a_wins"] + 0.5 * d["draws"], d["games"])
        rows.append((LABELS.get(name, f"{d['a']} vs {d['b']}"), d["score_a"], lo, hi, d["games"], TARGETS.get(name)))
    left, right, top, row_h = 250, 680, 50, 26
    height = top + row_h * len(rows) + 50
    x = lambda s: left + (right - left) * s
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="720" height="{height}" font-family="DejaVu Sans, Arial, sans-serif" font-size="11">',
           '<rect width="100%" height="100%" fill="white"/>',
           '<text x="10" y="20" font-size="14" fill="#333">Match results at 5 ms per call: score of A, Wilson 95 % interval, target</text>']
    for s in (0, 0.25, 0.5, 0.75, 1):
        style = 'stroke="#999" stroke-dasharray="4 3"' if s == 0.5 else 'stroke="#e0e0e0"'
        svg.append(f'<line x1="{x(s):.1f}" y1="{top - 8}" x2="{x(s):.1f}" y2="{height - 42}" {style}/>')
        svg.append(f'<text x="{x(s):.1f}" y="{height - 28}" text-anchor="middle" fill="#333">{s:g}</text>')
    for i, (label, score, lo, hi, games, target) in enumerate(rows):
        y = top + row_h * i + row_h / 2
        met = target is None or score >= target
        colour = "#2166ac" if met else "#b2182b"
        svg.append(f'<text x="{left - 8}" y="{y + 4:.1f}" text-anchor="end" fill="#333">{label} ({games})</text>')
        svg.append(f'<line x1="{x(lo):.1f}" y1="{y:.1f}" x2="{x(hi):.1f}" y2="{y:.1f}" stroke="{colour}" stroke-width="3"/>')
        svg.append(f'<circle cx="{x(score):.1f}" cy="{y:.1f}" r="5" fill="{colour}"/>')
        if target is not None:
            svg.append(f'<line class="target" x1="{x(target):.1f}" y1="{y - 8:.1f}" x2="{x(target):.1f}" y2="{y + 8:.1f}" stroke="#333" stroke-width="2"/>')
    svg.append(f'<text x="{(left + right) / 2:.0f}" y="{height - 12}" text-anchor="middle" fill="#333">score of A (games in brackets); '
               'black tick: the target; red: below it</text>')
    svg.append("</svg>")
    with open(out, "w") as f:
        f.write("\n".join(svg) + "\n")
    print(f"results_plot: {len(rows)} pairings -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
