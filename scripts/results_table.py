#!/usr/bin/env python3
"""Prints the markdown table of docs/results.md from the match JSON that scripts/results.sh writes.

Match JSON from staralgo 0.1 after 2026-12-16 carries the Wilson interval, the Elo interval, the
side-swapped pair score and the SPRT verdict; for older files the Wilson and Elo intervals are
recomputed from the counts and the pair score from the game log (NAME.jsonl) when it is there,
with the same formulas as src/planner/match_stats.cpp.

Usage: scripts/results_table.py OUT_DIR
"""
import glob
import json
import math
import os
import sys

Z95 = 1.959963984540054


def wilson(points, n):
    if n <= 0:
        return 0.0, 1.0
    p = points / n
    d = 1 + Z95 * Z95 / n
    c = (p + Z95 * Z95 / (2 * n)) / d
    h = Z95 * math.sqrt(p * (1 - p) / n + Z95 * Z95 / (4 * n * n)) / d
    return (0.0 if p == 0 else max(0.0, c - h)), (1.0 if p == 1 else min(1.0, c + h))


def elo(s):
    if s <= 0:
        return -800.0
    if s >= 1:
        return 800.0
    return max(-800.0, min(800.0, 400 * math.log10(s / (1 - s))))


def pairs_from_log(path):
    try:
        with open(path) as f:
            games = [json.loads(line) for line in f if line.strip()]
    except (OSError, ValueError):
        return None
    games.sort(key=lambda g: g["game"])
    scores = [1.0 if g["winner"] == "A" else 0.0 if g["winner"] == "B" else 0.5 for g in games]
    counts = [0] * 5
    for i in range(0, len(scores) - 1, 2):
        counts[round((scores[i] + scores[i + 1]) * 2)] += 1
    n = sum(counts)
    if n == 0:
        return None
    mean = sum(c * k / 4 for k, c in enumerate(counts)) / n
    ss = sum(c * (k / 4 - mean) ** 2 for k, c in enumerate(counts))
    sample = ss / (n - 1) if n > 1 else 0.0
    w = sum(c + 0.5 for c in counts)
    m = sum((c + 0.5) * k / 4 for k, c in enumerate(counts)) / w
    prior = sum((c + 0.5) * (k / 4 - m) ** 2 for k, c in enumerate(counts)) / w
    var = max(sample, prior)
    se = math.sqrt(var / n)
    return {"pairs": n, "score": mean, "variance": var, "ci95": [max(0.0, mean - Z95 * se), min(1.0, mean + Z95 * se)]}


def sprt_verdict(pairs, elo0=0.0, elo1=50.0, alpha=0.05, beta=0.05):
    s0, s1 = (1 / (1 + 10 ** (-e / 400)) for e in (elo0, elo1))
    llr = pairs["pairs"] * (s1 - s0) * (2 * pairs["score"] - s0 - s1) / (2 * pairs["variance"])
    return "H1" if llr >= math.log((1 - beta) / alpha) else "H0" if llr <= math.log(beta / (1 - alpha)) else "continue"


def main() -> int:
    folder = sys.argv[1] if len(sys.argv) > 1 else "build/results"
    print("| match | A | B | budget A / B | games | A wins | B wins | draws | score A (Wilson 95%) | Elo A-B (95%) "
          "| pair score (95%) | SPRT +50 vs 0 | A it/call |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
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
        if "elo_ci95" in d:
            lo, hi = d["ci95"]
            elo_lo, elo_hi = d["elo_ci95"]
            pairs = d["pairs"]
            verdict = d["sprt"]["verdict"] if d["sprt"]["elo0"] == 0 and d["sprt"]["elo1"] == 50 else "–"
        else:
            lo, hi = wilson(d["a_wins"] + 0.5 * d["draws"], d["games"])
            elo_lo, elo_hi = elo(lo), elo(hi)
            pairs = pairs_from_log(path[:-5] + ".jsonl")
            verdict = sprt_verdict(pairs) if pairs else "–"
        pair = f"{pairs['score']:.3f} ({pairs['ci95'][0]:.3f}–{pairs['ci95'][1]:.3f})" if pairs else "–"
        print(f"| {name} | {d['a']} | {d['b']} | {budget} | {d['games']} | {d['a_wins']} | {d['b_wins']} | {d['draws']} | "
              f"{d['score_a']:.3f} ({lo:.3f}–{hi:.3f}) | {elo(d['score_a']):+.0f} ({elo_lo:+.0f}…{elo_hi:+.0f}) | {pair} | {verdict} | "
              f"{d['a_iterations_per_call']:.0f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
