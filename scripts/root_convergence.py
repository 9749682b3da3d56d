#!/usr/bin/env python3
"""How the root decision of a search converges with its iterations.

For every scenario, plans once with a long search (the reference, two seeds) and several times
(seeds 1..S) at each of a list of iteration caps, and reports per cap:
  agree     the share of (scenario, seed) plans whose root choice (the chosen option's script,
            goal and fight, as `staralgo plan --json` lists it) is the reference's;
  unanimous the share of scenarios where every seed chose the same;
  wrong alike the share of scenarios where every seed chose the same and not the reference's
            choice: the search's bias at that cap, not its noise.
The two reference seeds' agreement bounds what the figure can reach. Deterministic (iteration
caps, no wall clock), so it runs on a busy machine.

Usage: scripts/root_convergence.py [--spec mctscd] [--iterations 1,100,700,3500,10000]
         [--reference 40000] [--seeds 3] [--jobs 2] [SCENARIO.json ...]
Without scenarios: every bundled one (data/scenarios/*.json) and the generated variants
(data/scenarios/variants/*/*.json, `scripts/make_variants.py`) when present.
"""
import argparse
import concurrent.futures
import glob
import json
import os
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


def root_choice(sa, scenario, spec, iterations, seed):
    out = subprocess.run([sa, "plan", "--scenario", scenario, "--algo", spec, "--budget-ms", "0", "--iterations", str(iterations),
                          "--seed", str(seed), "--json"], capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"root_convergence: staralgo plan failed on {scenario}: {out.stderr.strip()}")
    chosen = [(o["script"], o["goal"], o["fight"]) for o in json.loads(out.stdout)["options"] if o["chosen"]]
    return chosen[0] if chosen else None


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--staralgo", default=os.path.join(ROOT, "build/release/src/cli/staralgo"))
    ap.add_argument("--spec", default="mctscd")
    ap.add_argument("--reference-spec", default=None, help="the long search's spec (default: --spec)")
    ap.add_argument("--iterations", default="1,100,700,3500,10000")
    ap.add_argument("--reference", type=int, default=40000)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("scenarios", nargs="*")
    a = ap.parse_args()
    scenarios = a.scenarios or sorted(glob.glob(os.path.join(ROOT, "data/scenarios/*.json"))) + sorted(
        glob.glob(os.path.join(ROOT, "data/scenarios/variants/*/*.json")))
    caps = [int(x) for x in a.iterations.split(",")]
    ref_spec = a.reference_spec or a.spec
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        refs = {sc: (pool.submit(root_choice, a.staralgo, sc, ref_spec, a.reference, 101),
                     pool.submit(root_choice, a.staralgo, sc, ref_spec, a.reference, 202)) for sc in scenarios}
        runs = {(sc, cap, seed): pool.submit(root_choice, a.staralgo, sc, a.spec, cap, seed)
                for sc in scenarios for cap in caps for seed in range(1, a.seeds + 1)}
        refs = {sc: (r0.result(), r1.result()) for sc, (r0, r1) in refs.items()}
        runs = {k: f.result() for k, f in runs.items()}
    ref_ref = sum(r0 == r1 for r0, r1 in refs.values())
    print(f"{len(scenarios)} scenarios, {a.seeds} seeds a cap; reference {ref_spec} at {a.reference} iterations "
          f"(its two seeds agree on {ref_ref} of {len(scenarios)})")
    print(f"| {a.spec}: iterations | agree with the reference | unanimous across seeds | wrong alike |")
    print("|---|---|---|---|")
    for cap in caps:
        agree = sum(runs[(sc, cap, s)] == refs[sc][0] for sc in scenarios for s in range(1, a.seeds + 1))
        alike = [sc for sc in scenarios if len({runs[(sc, cap, s)] for s in range(1, a.seeds + 1)}) == 1]
        wrong = sum(runs[(sc, cap, 1)] != refs[sc][0] for sc in alike)
        n = len(scenarios) * a.seeds
        print(f"| {cap} | {agree / n:.3f} ({agree} / {n}) | {len(alike) / len(scenarios):.3f} | {wrong / len(scenarios):.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
