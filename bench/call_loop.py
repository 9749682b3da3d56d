#!/usr/bin/env python3
"""Planner calls on one unchanging position, through the Python module: what an MCTSCD iteration
costs call after call while tree reuse keeps matching the same root (docs/algorithms.md, tree
reuse; docs/benchmarks.md), and what Planner.prepare costs on a fresh planner.

Each call searches a fixed number of iterations (deterministic work, so the µs per iteration
compare), the frame advancing by --frame-step (0: the same frame) while the units stay put.

Usage: PYTHONPATH=build/release/python bench/call_loop.py SCENARIO [--spec mctscd]
       [--calls 40] [--iterations 200] [--frame-step 24]
"""
import argparse
import time

import staralgo as sa


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario")
    ap.add_argument("--spec", default="mctscd")
    ap.add_argument("--calls", type=int, default=40)
    ap.add_argument("--iterations", type=int, default=200)
    ap.add_argument("--frame-step", type=int, default=24)
    a = ap.parse_args()
    sc = sa.load_scenario(a.scenario)
    snap = sc.snapshot(0)
    prepare_ms = []
    for seed in range(1, 6):
        fresh = sa.Planner(sc.graph, a.spec, seed=seed)
        t0 = time.perf_counter()
        fresh.prepare(snap)
        prepare_ms.append((time.perf_counter() - t0) * 1e3)
    prepare_ms.sort()
    print(f"prepare: median {prepare_ms[2]:.2f} ms (range {prepare_ms[0]:.2f}-{prepare_ms[-1]:.2f}) over 5 fresh planners")
    p = sa.Planner(sc.graph, a.spec, seed=3)
    p.prepare(snap)
    f0 = snap["frame"]
    print("call  depth  nodes  us/iteration")
    for i in range(a.calls):
        snap["frame"] = f0 + a.frame_step * i
        st = p.plan(snap, budget_ms=0, iterations=a.iterations)["stats"]
        if i % 5 == 0 or i == a.calls - 1:
            print(f"{i:4d}  {st['max_depth']:5d}  {st['nodes']:5d}  {st['elapsed_us'] / max(1, st['iterations']):12.1f}")


if __name__ == "__main__":
    main()
