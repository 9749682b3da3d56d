"""Runs every `staralgo ... --json` command once on bundled data and validates its output against
docs/schemas/<format>.schema.json (JSON Schema 2020-12, Debian's python3-jsonschema).
Usage: validate_outputs.py STARALGO DATA_DIR SCHEMA_DIR"""
import json
import subprocess
import sys

import jsonschema

staralgo, data, schemas = sys.argv[1:4]
runs = {
    "plan": ["plan", "--scenario", f"{data}/scenarios/destination-small.json", "--iterations", "20", "--budget-ms", "0"],
    "match": ["match", "--scenario", f"{data}/scenarios/fightingspirit-small.json", "--scenario",
              f"{data}/scenarios/destination-small.json", "--a", "hold", "--b", "attack-nearest",
              "--games", "4", "--iterations", "1", "--budget-ms", "0", "--quiet"],
    "bench": ["bench", "--data", data],
    "combat": ["combat", "--a", "4 Terran_Marine", "--b", "3 Zerg_Zergling"],
    "map": ["map", "analyze", f"{data}/maps/sscait/Python.map"],
    "algorithms": ["algorithms"],
    "units": ["units"],
    "unit": ["units", "Protoss_Zealot"],
    "fidelity": ["fidelity", "--data", f"{data}/combats/sparcraft_dev.jsonl", "--disagreements"],
}
failed = 0
for name, args in runs.items():
    out = subprocess.run([staralgo, *args, "--json"], capture_output=True, text=True)
    if out.returncode != 0:
        print(f"{name}: exit {out.returncode}: {out.stderr.strip()}")
        failed += 1
        continue
    doc = json.loads(out.stdout)
    with open(f"{schemas}/staralgo-{name}.schema.json") as f:
        schema = json.load(f)
    try:
        jsonschema.validate(doc, schema, cls=jsonschema.Draft202012Validator)
        print(f"{name}: valid ({doc['format']} {doc['version']})")
        if name == "match":  # the per-scenario split adds up to the totals
            per = doc["per_scenario"]
            sums = {k: sum(p[k] for p in per) for k in ("games", "a_wins", "b_wins", "draws")}
            totals = {k: doc[k] for k in sums}
            if [p["scenario"] for p in per] != doc["scenarios"] or sums != totals or any(p["games"] != 2 for p in per):
                print(f"match: per_scenario {per} does not add up to {totals}")
                failed += 1
    except jsonschema.ValidationError as e:
        print(f"{name}: INVALID at {list(e.absolute_path)}: {e.message}")
        failed += 1
sys.exit(1 if failed else 0)
