#!/usr/bin/env python3
"""Writes mirror scenarios the planner's defaults were never tuned on.

Each bundled map gets the armies, buildings, upgrades and production of another map's mirror
(so another race or army on that map), scaled from a quarter-sized skirmish to twice the army,
at the donor's frame (its tech fits its army). The bases are the map's own mirror's start
locations. The output is deterministic: the same files come out of the same bundled scenarios.

    python3 scripts/make_variants.py [--shift 5] [--out data/scenarios/variants/shift5]

The shift picks the donor (map i takes the mirror of map i + shift, in name order); different
shifts give different sets. docs/results.md, "Generalisation", says what they are used for.
"""
import argparse
import copy
import glob
import json
import os

SCALES = [0.5, 2.0, 1.0, 1.5, 0.25]
RACE = {"Protoss": "P", "Terran": "T", "Zerg": "Z"}


def race_of(scenario):
    first = scenario["sides"][0]["squads"][0]["units"][0]["type"]
    return RACE[first.split("_", 1)[0]]


def scaled(units, factor):
    out = []
    for u in units:
        n = max(1, round(u["count"] * factor))
        out.append({"type": u["type"], "count": n})
    return out


def rebase(at, start_of):
    """The donor's {"start"|"natural": k} placements moved to the target map's start ids."""
    key, value = next(iter(at.items()))
    if key in ("start", "natural"):
        return {key: start_of[value]}
    raise ValueError(f"placement {at} cannot be moved to another map")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--scenarios", default=os.path.join(here, "..", "data", "scenarios"))
    ap.add_argument("--out", help="default: data/scenarios/variants/shift<SHIFT>")
    ap.add_argument("--shift", type=int, default=5)
    args = ap.parse_args()

    if args.out is None:
        args.out = os.path.join(here, "..", "data", "scenarios", "variants", f"shift{args.shift}")
    files = sorted(glob.glob(os.path.join(args.scenarios, "*-mirror.json")))
    mirrors = [json.load(open(f)) for f in files]
    if not mirrors:
        raise SystemExit(f"no *-mirror.json in {args.scenarios}")
    os.makedirs(args.out, exist_ok=True)
    for i, target in enumerate(mirrors):
        donor = mirrors[(i + args.shift) % len(mirrors)]
        factor = SCALES[(i + args.shift) % len(SCALES)]
        # Donor side s's start id -> the target's start id for side s.
        start_of = {}
        for s in range(2):
            donor_start = donor["sides"][s]["buildings"][0]["at"]["start"]
            start_of[donor_start] = target["sides"][s]["buildings"][0]["at"]["start"]
        v = {
            "name": f"{target['name'].removesuffix('-mirror')}-{race_of(donor)}x{factor:g}",
            "description": (f"Variant mirror on {os.path.basename(target['map'])}: the armies of "
                            f"{donor['name']} scaled by {factor:g} (scripts/make_variants.py, shift {args.shift})."),
            "map": os.path.relpath(os.path.join(args.scenarios, target["map"]), args.out),
            "frame": donor["frame"],
            "frame_limit": donor["frame_limit"],
            "sides": [],
        }
        for s in range(2):
            side = copy.deepcopy(donor["sides"][s])
            for b in side.get("buildings", []):
                b["at"] = rebase(b["at"], start_of)
            for q in side["squads"]:
                q["at"] = rebase(q["at"], start_of)
                q["units"] = scaled(q["units"], factor)
            for p in side.get("production", []):
                p["at"] = rebase(p["at"], start_of)
                p["units"] = scaled(p["units"], factor)
            v["sides"].append(side)
        path = os.path.join(args.out, v["name"] + ".json")
        with open(path, "w") as f:
            json.dump(v, f, indent=1)
            f.write("\n")
        print(path)


if __name__ == "__main__":
    main()
