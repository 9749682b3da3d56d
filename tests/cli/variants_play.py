#!/usr/bin/env python3
"""The variant mirrors of scripts/make_variants.py (docs/results.md, "Generalisation") are
scenarios the planner can play: the generator is deterministic, every variant is a mirror (both
sides the same army, buildings and production), each one loads and plans, and one game of each
set is played to its end. The same for the mirrors it places on the bundled grids without start
locations (`--grid-maps`), whose two bases must also lie apart, and for the spread-squad mirrors
(`--spread 8`), whose squads must each stand in a region of their own with three units or more.

Usage: variants_play.py STARALGO SCRIPTS_DIR SCENARIOS_DIR
"""
import filecmp
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile


def army(side):
    units = sorted((u["type"], u["count"]) for q in side["squads"] for u in q["units"])
    production = sorted((p["start"], p["every"], tuple(sorted((u["type"], u["count"]) for u in p["units"])))
                        for p in side.get("production", []))
    return units, sorted(b["type"] for b in side.get("buildings", [])), production, side.get("upgrades", "")


def main() -> int:
    sa, scripts, scenarios = sys.argv[1:4]
    failures = []
    tmp = tempfile.mkdtemp(prefix="staralgo-variants-")
    grids = os.path.join(scenarios, "..", "maps", "sc1")
    n_grids = len([m for m in glob.glob(os.path.join(grids, "*.map")) if not os.path.exists(m[:-4] + ".starts.txt")])
    n_mirrors = len(glob.glob(os.path.join(scenarios, "*-mirror.json")))
    sets = [(f"shift {k}", ["--shift", str(k)], n_mirrors) for k in (3, 5)]
    sets.append(("grids", ["--shift", "0", "--grid-maps", grids, "--staralgo", sa], n_grids))
    sets.append(("spread 8", ["--spread", "8", "--staralgo", sa], n_mirrors))
    for label, extra, expected in sets:
        outs = [os.path.join(tmp, f"{label.replace(' ', '')}-{k}") for k in (0, 1)]
        for out in outs:
            subprocess.run([sys.executable, os.path.join(scripts, "make_variants.py"), "--scenarios", scenarios,
                            "--out", out] + extra, check=True, capture_output=True)
        files = sorted(glob.glob(os.path.join(outs[0], "*.json")))
        if len(files) != expected or expected == 0:
            failures.append(f"{label}: {len(files)} variants, {expected} expected")
        names = [os.path.basename(f) for f in files]
        same, diff, errs = filecmp.cmpfiles(outs[0], outs[1], names, shallow=False)
        if diff or errs:
            failures.append(f"{label}: two runs differ in {diff + errs}")
        for f in files:
            s = json.load(open(f))
            if army(s["sides"][0]) != army(s["sides"][1]):
                failures.append(f"{f}: the two sides differ")
            bases = [json.dumps(side["buildings"][0]["at"]) for side in s["sides"]]
            if bases[0] == bases[1]:
                failures.append(f"{f}: both sides' first building stands at {bases[0]}")
            r = subprocess.run([sa, "plan", "--scenario", f, "--budget-ms", "0", "--iterations", "30", "--json"],
                               capture_output=True, text=True, timeout=120)
            if r.returncode != 0:
                failures.append(f"{f}: plan exit {r.returncode}: {r.stderr.strip()}")
                continue
            plan = json.loads(r.stdout)["plan"]
            if len(plan) != len(s["sides"][0]["squads"]):
                failures.append(f"{f}: {len(plan)} orders for {len(s['sides'][0]['squads'])} squads")
            if label.startswith("spread"):
                regions = [o["region"] for o in plan]
                sizes = [sum(u["count"] for u in q["units"]) for q in s["sides"][0]["squads"]]
                if len(set(regions)) != len(regions) or len(regions) < 3 or min(sizes) < 3:
                    failures.append(f"{f}: squads in regions {regions} with {sizes} units")
        if files:
            r = subprocess.run([sa, "match", "--scenario", files[0], "--a", "mctscd", "--b", "negamax", "--games", "1",
                                "--budget-ms", "0", "--iterations", "5", "--json", "--quiet"],
                               capture_output=True, text=True, timeout=300)
            if r.returncode != 0 or json.loads(r.stdout)["games"] != 1:
                failures.append(f"{files[0]}: match exit {r.returncode}: {r.stderr.strip()}")
    shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print("FAIL", f)
    print(f"variants: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
