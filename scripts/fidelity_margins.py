#!/usr/bin/env python3
"""How far off, not only who wins: the combat model's hit-point margins against SparCraft's.

For every fight `staralgo fidelity` scores (no draw, no caveat it leaves out), runs
`staralgo combat --json` with its defaults and compares the margin
    m = (a's hit points left / a's at the start) - (b's left / b's at the start)
of our prediction with SparCraft's. Prints the mean error (ours - SparCraft's: positive means we
favour side a) and mean absolute error by category, by which side is more melee (its share of
hit points in units reaching at most 32 px, as scripts/fidelity_split.py counts it), and, for each
unit type present on one side only, the error from that side's view (positive: we over-rate
armies with that type). With --no-protoss the same over fights without shields.

    python3 scripts/fidelity_margins.py [--bin build/release/src/cli/staralgo]
        [--data data/combats/sparcraft_dev.jsonl] [--units data/units/bw_units.csv] [--no-protoss]
        [-- extra combat flags]
"""
import argparse
import json
import statistics
import subprocess

from fidelity_split import load_units, melee_share, scored


def army_text(side):
    return ", ".join(f'{e["count"]} {e["type"]}' for e in side)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default="build/release/src/cli/staralgo")
    ap.add_argument("--data", default="data/combats/sparcraft_dev.jsonl")
    ap.add_argument("--units", default="data/units/bw_units.csv")
    ap.add_argument("--no-protoss", action="store_true", help="only fights without shields")
    ap.add_argument("extra", nargs="*", help="flags passed to staralgo combat")
    args = ap.parse_args()
    units = load_units(args.units)

    rows = []
    for line in open(args.data):
        if not line.strip():
            continue
        f = json.loads(line)
        if not scored(f):
            continue
        a, b = army_text(f["a"]), army_text(f["b"])
        if args.no_protoss and ("Protoss" in a or "Protoss" in b):
            continue
        r = subprocess.run([args.bin, "combat", "--a", a, "--b", b, "--json"] + args.extra,
                           capture_output=True, text=True, check=True)
        out = json.loads(r.stdout)
        start = f["hp_start"]
        theirs = f["hp_end"]["a"] / start["a"] - f["hp_end"]["b"] / start["b"]
        left = {s: sum(e["hp"] * e["count"] for e in out["survivors"][s]) for s in ("a", "b")}
        ours = left["a"] / start["a"] - left["b"] / start["b"]
        types_a = {e["type"] for e in f["a"]}
        types_b = {e["type"] for e in f["b"]}
        rows.append({"cat": f["category"], "err": ours - theirs, "wrong": out["winner"] != f["winner"],
                     "melee": melee_share(f["a"], units) - melee_share(f["b"], units), "a": types_a, "b": types_b})

    def report(name, sel, sign=lambda r: 1):
        s = [r for r in rows if sel(r)]
        if not s:
            return
        errs = [sign(r) * r["err"] for r in s]
        print(f"{name:34s} fights {len(s):4d}  wrong {sum(r['wrong'] for r in s):3d}  "
              f"mean error {statistics.mean(errs):+.3f}  mean |error| {statistics.mean(abs(e) for e in errs):.3f}")

    report("all", lambda r: True)
    for c in sorted({r["cat"] for r in rows}):
        report(f"  {c}", lambda r, c=c: r["cat"] == c)
    report("a the more melee (by > 0.3)", lambda r: r["melee"] > 0.3)
    report("b the more melee (by > 0.3)", lambda r: r["melee"] < -0.3)
    print("by unit type, from the view of the side that has it (positive: over-rated)")
    for t in sorted(set().union(*(r["a"] | r["b"] for r in rows))):
        report(f"  {t}", lambda r, t=t: (t in r["a"]) != (t in r["b"]), lambda r, t=t: 1 if t in r["a"] else -1)


if __name__ == "__main__":
    main()
