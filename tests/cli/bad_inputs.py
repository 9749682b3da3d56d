#!/usr/bin/env python3
"""Feeds the CLI every hostile input we know of (the fuzz corpora's regressions and the
reliability issue's list) and counts the answers: a named error (exit 1 or 2, message on
stderr) or a correct run (exit 0) is fine; "internal error" (exit 3), a signal, a hang, silence or raw control bytes echoed to the
terminal is not.

Usage: bad_inputs.py STARALGO DATA_DIR CORPUS_DIR
"""
import glob
import os
import subprocess
import sys
import tempfile


def main() -> int:
    sa, data, corpus = sys.argv[1:4]
    tmp = tempfile.mkdtemp(prefix="staralgo-bad-")
    graph = os.path.join(data, "maps", "staralgo-benchmark.graph.json")
    small = os.path.join(data, "scenarios", "fightingspirit-small.json")
    cases = []
    for f in sorted(glob.glob(os.path.join(corpus, "scenario_plan", "*.json"))):
        cases.append(["plan", "--scenario", f, "--map", graph, "--budget-ms", "1"])
        cases.append(["match", "--scenario", f, "--map", graph, "--games", "2", "--budget-ms", "0", "--iterations", "1", "--quiet"])
    for f in sorted(glob.glob(os.path.join(corpus, "region_graph", "*.json"))):
        cases.append(["plan", "--scenario", small, "--map", f, "--budget-ms", "1"])
    for i, f in enumerate(sorted(glob.glob(os.path.join(corpus, "map", "*")))):
        cases.append(["map", "analyze", f, "--json"])
    for f in sorted(glob.glob(os.path.join(corpus, "fight", "*.txt"))):
        with open(f, encoding="latin-1") as fh:
            a, _, b = fh.read().partition("|")
        cases.append(["combat", "--a", a, "--b", b])
    for f in sorted(glob.glob(os.path.join(corpus, "spec", "*.txt"))):
        with open(f, encoding="latin-1") as fh:
            cases.append(["plan", "--scenario", small, "--algo", fh.read(), "--budget-ms", "1"])
    empty = os.path.join(tmp, "empty.jsonl")
    open(empty, "w").close()
    garbage = os.path.join(tmp, "garbage.json")
    with open(garbage, "wb") as fh:
        fh.write(bytes(range(256)) * 8)
    cases += [
        ["fidelity", "--data", "/nonexistent/fights.jsonl"], ["fidelity", "--data", empty], ["fidelity", "--data", tmp],
        ["bench", "--data", "/nope"], ["plan", "--scenario", tmp], ["plan", "--scenario", garbage],
        ["map", "analyze", garbage], ["map", "analyze", tmp], ["units", "Terran_" + "x" * 100000],
        ["units", "\x01\x02\xff"], ["combat", "--a", "12 Terran_Marine", "--b", "0 Zerg_Zergling"],
        ["plan", "--scenario", small, "--budget-ms", "1e13"], ["plan", "--scenario", small, "--iterations", "-1"],
        ["plan", "--scenario", small, "--threads", "0"], ["match", "--scenario", small, "--games", "0"],
        ["match", "--scenario", small, "--budget-ms", "0", "--iterations", "1", "--games", "2", "--sprt-elo0", "50", "--sprt-elo1", "0"],
        ["frobnicate"],
    ]
    # These are wrong whatever the command does with them: they must fail (they once exited 0).
    big = os.path.join(tmp, "big-count.jsonl")
    with open(os.path.join(data, "combats", "sparcraft_dev.jsonl")) as fh, open(big, "w") as out:
        out.write(fh.readline().replace('"count":2', '"count":1e9', 1))
    must_fail = [["fidelity", "--data", big], ["fidelity", "--data", empty], ["fidelity", "--data", tmp], ["plan", "--scenario", tmp],
                 ["combat", "--a", "12 Terran_Marine", "--b", "0 Zerg_Zergling"]]
    cases += must_fail
    bad = 0
    for args in cases:
        try:
            r = subprocess.run([sa] + args, capture_output=True, timeout=120)
        except subprocess.TimeoutExpired:
            print("HANG:", " ".join(a[:60] for a in args))
            bad += 1
            continue
        err = r.stderr.decode("utf-8", "replace")
        if r.returncode < 0 or r.returncode == 3 or "internal error" in err:
            print(f"BAD (exit {r.returncode}):", " ".join(a[:60] for a in args), "->", err[:200])
            bad += 1
        elif args in must_fail and r.returncode == 0:
            print("ACCEPTED (exit 0):", " ".join(a[:60] for a in args))
            bad += 1
        elif r.returncode != 0 and not err.strip():
            print(f"SILENT (exit {r.returncode}):", " ".join(a[:60] for a in args))
            bad += 1
        elif any(b < 0x20 and b not in (0x0A, 0x09, 0x0D) for b in r.stderr):
            print("RAW BYTES on stderr:", " ".join(a[:60] for a in args))
            bad += 1
    print(f"bad inputs: {len(cases)} tried, {bad} crashes, hangs or internal errors")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
