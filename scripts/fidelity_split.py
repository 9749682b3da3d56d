#!/usr/bin/env python3
"""Splits the combat model's disagreements with SparCraft by the kind of army that won.

Usage: staralgo fidelity --disagreements --json > d.json
       python3 scripts/fidelity_split.py d.json [data/combats/sparcraft_dev.jsonl] [data/units/bw_units.csv]

A fight's "melee share" is the share of an army's hit points and shields in mobile units whose
ground weapon reaches at most 32 px (melee units and Firebats). A fight counts as won by the
more melee army when the winner's share exceeds the loser's by more than 0.3, by the more
ranged army when it falls short by more than 0.3, and as mixed otherwise; fights whose units
carry shields (the `shields_as_hp` caveat: SparCraft's shield rule differs from Brood War's)
are counted apart. Prints, for the model `staralgo combat` runs, wrong / scored per class.
"""
import collections
import csv
import json
import sys

LEFT_OUT = ("goliath_air_weapon", "scout_air_weapon", "one_sided")  # as staralgo fidelity


def scored(fight):
    """True for the fights staralgo fidelity scores."""
    return fight["winner"] != "draw" and not any(c in LEFT_OUT for c in fight.get("caveats", []))


def load_units(path="data/units/bw_units.csv"):
    return {r["name"]: r for r in csv.DictReader(open(path))}


def melee_share(army, units):
    """The share of an army's hit points and shields in mobile units reaching at most 32 px."""
    total = melee = 0.0
    for e in army:
        u = units[e["type"]]
        pool = (float(u["hit_points"]) + float(u["shields"])) * e["count"]
        reach = float(u["ground_max_range_px"]) if u["ground_max_range_px"] else float("inf")
        total += pool
        if u["category"] == "unit" and reach <= 32:
            melee += pool
    return melee / total if total else 0.0


def main():
    report = json.load(open(sys.argv[1]))
    fights = sys.argv[2] if len(sys.argv) > 2 else "data/combats/sparcraft_dev.jsonl"
    units = load_units(sys.argv[3]) if len(sys.argv) > 3 else load_units()
    model = next(p for p in report["predictors"] if p["predictor"] == "decreased")
    wrong = {d["id"] for d in model["disagreements"]}

    count = collections.Counter()
    for n, line in enumerate(open(fights), 1):
        if not line.strip():
            continue
        j = json.loads(line)
        if not scored(j):
            continue
        a, b = melee_share(j["a"], units), melee_share(j["b"], units)
        d = a - b if j["winner"] == "a" else b - a
        kind = "more melee won" if d > 0.3 else "more ranged won" if d < -0.3 else "mixed"
        shields = "shield caveat" if "shields_as_hp" in j.get("caveats", []) else "no shield caveat"
        count[(shields, kind, j.get("id", f"line {n}") in wrong)] += 1
    for shields in ("no shield caveat", "shield caveat"):
        cells = [f"{k}: {count[(shields, k, True)]} / {count[(shields, k, True)] + count[(shields, k, False)]}"
                 for k in ("more melee won", "mixed", "more ranged won")]
        print(f"{shields:18} " + "   ".join(cells))


if __name__ == "__main__":
    main()
