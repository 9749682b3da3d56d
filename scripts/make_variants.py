#!/usr/bin/env python3
"""Writes mirror scenarios the planner's defaults were never tuned on.

Each bundled map gets the armies, buildings, upgrades and production of another map's mirror
(so another race or army on that map), scaled from a quarter-sized skirmish to twice the army,
at the donor's frame (its tech fits its army). The bases are the map's own mirror's start
locations. The output is deterministic: the same files come out of the same bundled scenarios.

    python3 scripts/make_variants.py [--shift 5] [--out data/scenarios/variants/shift5]

The shift picks the donor (map i takes the mirror of map i + shift, in name order); different
shifts give different sets. docs/results.md, "Generalisation", says what they are used for.

With --grid-maps DIR the maps are instead the grids in DIR that have no start locations (the
`sc1` grids: real Brood War maps the planner was never tuned on): each takes the mirror of
bundled scenario i + shift at its scale, and the two bases are placed by a rule read off the
map's own analysis (`staralgo map analyze --json`): the two regions of at least 100,000 px² in
the largest component that lie farthest apart by ground path (region centre to chokepoint to
region centre), each side's natural the first region on its path to the other's base.

    python3 scripts/make_variants.py --grid-maps data/maps/sc1 [--shift 0]

With --spread N each bundled mirror keeps its own armies, scaled by 1.5, but dealt unit by unit
into up to N squads a side (mixed types, about equal sizes; at least three units each), placed in
the N regions of the side's own half nearest its start by ground path (ranked the same way for
both sides): many small squads spread over the map, where the bundled mirrors have two to four.

    python3 scripts/make_variants.py --spread 8 [--out data/scenarios/variants/spread8]
"""
import argparse
import copy
import glob
import heapq
import json
import os
import subprocess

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


def moved_side(side, place, factor):
    """A copy of a donor's side with every placement replaced by place(at) and counts scaled."""
    side = copy.deepcopy(side)
    for b in side.get("buildings", []):
        b["at"] = place(b["at"])
    for q in side["squads"]:
        q["at"] = place(q["at"])
        q["units"] = scaled(q["units"], factor)
    for p in side.get("production", []):
        p["at"] = place(p["at"])
        p["units"] = scaled(p["units"], factor)
    return side


def write(variant, out_dir):
    path = os.path.join(out_dir, variant["name"] + ".json")
    with open(path, "w") as f:
        json.dump(variant, f, indent=1)
        f.write("\n")
    print(path)


def ground_paths(analysis, source):
    """Shortest ground path lengths and predecessors from region `source` over the chokepoints."""
    centre = {r["id"]: r["center"] for r in analysis["regions"]}
    edges = {r["id"]: [] for r in analysis["regions"]}
    for c in analysis["chokepoints"]:
        a, b = c["regions"]
        w = (sum((x - y) ** 2 for x, y in zip(centre[a], c["center"])) ** 0.5 +
             sum((x - y) ** 2 for x, y in zip(c["center"], centre[b])) ** 0.5)
        edges[a].append((b, w))
        edges[b].append((a, w))
    dist, prev, heap = {source: 0.0}, {}, [(0.0, source)]
    while heap:
        d, r = heapq.heappop(heap)
        if d > dist[r]:
            continue
        for n, w in edges[r]:
            if d + w < dist.get(n, float("inf")):
                dist[n], prev[n] = d + w, r
                heapq.heappush(heap, (d + w, n))
    return dist, prev


def grid_bases(analysis, min_size=100_000.0):
    """(start, natural) region ids of the two sides, by the rule in the module's docstring."""
    regions = analysis["regions"]
    size_of = {}
    for r in regions:
        size_of[r["component"]] = size_of.get(r["component"], 0.0) + r["size_px2"]
    main = max(sorted(size_of), key=lambda c: size_of[c])
    candidates = [r["id"] for r in regions if r["component"] == main and r["size_px2"] >= min_size]
    best = None
    for a in candidates:
        dist, _ = ground_paths(analysis, a)
        for b in candidates:
            if b > a and b in dist and (best is None or dist[b] > best[0]):
                best = (dist[b], a, b)
    if best is None:
        raise SystemExit(f"{analysis['map']}: no two connected regions of {min_size:g} px2 or more")
    _, a, b = best
    out = []
    for me, them in ((a, b), (b, a)):
        _, prev = ground_paths(analysis, them)
        first = prev.get(me, me)  # the path from me to them, read backwards from them's tree
        out.append((me, first if first != them else me))
    return out


def grid_variants(args, mirrors):
    maps = sorted(f for f in glob.glob(os.path.join(args.grid_maps, "*.map"))
                  if not os.path.exists(f.removesuffix(".map") + ".starts.txt"))
    if not maps:
        raise SystemExit(f"no grid without start locations in {args.grid_maps}")
    for i, path in enumerate(maps):
        analysis = json.loads(subprocess.run([args.staralgo, "map", "analyze", path, "--json"], check=True,
                                             capture_output=True, text=True).stdout)
        centre = {r["id"]: r["center"] for r in analysis["regions"]}
        bases = grid_bases(analysis)
        donor = mirrors[(i + args.shift) % len(mirrors)]
        factor = SCALES[(i + args.shift) % len(SCALES)]
        name = os.path.basename(path).removesuffix(".map")
        v = {
            "name": f"{name.lower()}-{race_of(donor)}x{factor:g}",
            "description": (f"Variant mirror on the grid {name}: the armies of {donor['name']} scaled by "
                            f"{factor:g}, bases in regions {bases[0][0]} and {bases[1][0]} "
                            f"(scripts/make_variants.py --grid-maps, shift {args.shift})."),
            "map": os.path.relpath(path, args.out),
            "frame": donor["frame"],
            "frame_limit": donor["frame_limit"],
            "sides": [],
        }
        for s in range(2):
            where = {"start": centre[bases[s][0]], "natural": centre[bases[s][1]]}

            def place(at):
                key = next(iter(at))
                if key not in where:
                    raise ValueError(f"placement {at} cannot be moved to another map")
                return {"position": where[key]}

            v["sides"].append(moved_side(donor["sides"][s], place, factor))
        write(v, args.out)


def start_regions(analysis, map_path):
    """Region id of each start location (the .starts.txt tiles), in file order: the region with
    bases whose centre is nearest the start's position."""
    starts = []
    with open(map_path.removesuffix(".map") + ".starts.txt") as f:
        for line in f:
            if line.strip():
                x, y = (float(v) for v in line.split()[:2])
                starts.append((x * 32 + 64, y * 32 + 48))
    with_bases = [r for r in analysis["regions"] if r["bases"] > 0]
    return [min(with_bases, key=lambda r: (r["center"][0] - x) ** 2 + (r["center"][1] - y) ** 2)["id"]
            for x, y in starts]


def spread_variants(args, files, mirrors):
    for path, m in zip(files, mirrors):
        map_path = os.path.normpath(os.path.join(os.path.dirname(path), m["map"]))
        analysis = json.loads(subprocess.run([args.staralgo, "map", "analyze", map_path, "--json"], check=True,
                                             capture_output=True, text=True).stdout)
        centre = {r["id"]: r["center"] for r in analysis["regions"]}
        starts = start_regions(analysis, map_path)
        mine = [starts[side["buildings"][0]["at"]["start"]] for side in m["sides"]]
        dist = [ground_paths(analysis, r)[0] for r in mine]
        inf = float("inf")
        ranked = []
        for s in range(2):
            own = [r for r in dist[s] if dist[s][r] < dist[1 - s].get(r, inf)]
            ranked.append(sorted(own, key=lambda r: (dist[s][r], r)))
        v = {
            "name": f"{m['name'].removesuffix('-mirror')}-spread{args.spread}",
            "description": (f"Variant mirror on {os.path.basename(m['map'])}: {m['name']}'s armies scaled by 1.5 and "
                            f"dealt into up to {args.spread} squads a side over the side's own half "
                            f"(scripts/make_variants.py --spread {args.spread})."),
            "map": os.path.relpath(map_path, args.out),
            "frame": m["frame"],
            "frame_limit": m["frame_limit"],
            "sides": [],
        }
        units = [[t for q in side["squads"] for u in scaled(q["units"], 1.5) for t in [u["type"]] * u["count"]]
                 for side in m["sides"]]
        n = max(1, min(args.spread, min(len(u) for u in units) // 3, len(ranked[0]), len(ranked[1])))
        for s in range(2):
            side = copy.deepcopy(m["sides"][s])
            deal = [[] for _ in range(n)]
            for k, t in enumerate(sorted(units[s])):
                deal[k % n].append(t)
            side["squads"] = []
            for i, d in enumerate(deal):
                counts = {}
                for t in d:
                    counts[t] = counts.get(t, 0) + 1
                side["squads"].append({"id": i + 1, "at": {"position": centre[ranked[s][i]]},
                                       "units": [{"type": t, "count": c} for t, c in sorted(counts.items())]})
            v["sides"].append(side)
        write(v, args.out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--scenarios", default=os.path.join(here, "..", "data", "scenarios"))
    ap.add_argument("--out", help="default: data/scenarios/variants/shift<SHIFT>")
    ap.add_argument("--shift", type=int, default=5)
    ap.add_argument("--grid-maps", help="place the armies on these grids instead (see above)")
    ap.add_argument("--spread", type=int, default=0, help="deal each mirror's armies into up to this many squads (see above)")
    ap.add_argument("--staralgo", default=os.path.join(here, "..", "build", "release", "src", "cli", "staralgo"))
    args = ap.parse_args()

    if args.out is None:
        leaf = f"grid{args.shift}" if args.grid_maps else f"spread{args.spread}" if args.spread else f"shift{args.shift}"
        args.out = os.path.join(here, "..", "data", "scenarios", "variants", leaf)
    files = sorted(glob.glob(os.path.join(args.scenarios, "*-mirror.json")))
    mirrors = [json.load(open(f)) for f in files]
    if not mirrors:
        raise SystemExit(f"no *-mirror.json in {args.scenarios}")
    os.makedirs(args.out, exist_ok=True)
    if args.grid_maps:
        grid_variants(args, mirrors)
        return
    if args.spread:
        spread_variants(args, files, mirrors)
        return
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
            v["sides"].append(moved_side(donor["sides"][s], lambda at: rebase(at, start_of), factor))
        write(v, args.out)


if __name__ == "__main__":
    main()
