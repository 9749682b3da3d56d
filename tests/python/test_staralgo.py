"""The Python module end to end (run by ctest as python.pytest, with PYTHONPATH at the build's
python/ folder and STARALGO_DATA at the project's data/)."""
import os
import threading
import time

import pytest

import staralgo as sa

DATA = os.environ.get("STARALGO_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
FS_MAP = os.path.join(DATA, "maps", "sscait", "FightingSpirit.map")
MID = os.path.join(DATA, "scenarios", "fightingspirit-mid.json")
SMALL = os.path.join(DATA, "scenarios", "fightingspirit-small.json")


@pytest.fixture(scope="module")
def analysis():
    return sa.analyze_map(FS_MAP)


@pytest.fixture(scope="module")
def mid(analysis):
    return sa.load_scenario(MID, graph=analysis.graph)


def test_version_and_catalogue():
    assert sa.__version__.count(".") == 2
    names = [a["name"] for a in sa.algorithms()]
    assert "mctscd" in names and "negamax" in names and "hold" in names
    mctscd = next(a for a in sa.algorithms() if a["name"] == "mctscd")
    assert any(p["key"] == "c" for p in mctscd["params"])


def test_map_analysis(analysis):
    g = analysis.graph
    assert len(g) == len(analysis.regions) > 10
    assert len(analysis.chokepoints) >= len(g) - 1  # a connected map needs at least a tree of passages
    starts = [b for b in analysis.bases if b["is_start"]]
    assert len(starts) == 4  # Fighting Spirit is a four-player map
    c = analysis.chokepoints[0]
    assert c["b"] in g.neighbours(c["a"])
    assert 0 < g.ground_distance(c["a"], c["b"]) < float("inf")
    r = analysis.regions[3]
    assert analysis.region_at(r["center"]) is not None
    svg = analysis.svg()
    assert svg.startswith("<svg") or svg.startswith("<?xml")
    assert svg.count("<line") + svg.count("<path") + svg.count("<polygon") + svg.count("<rect") > 10


def test_graph_json_round_trip(analysis):
    g = analysis.graph
    again = sa.graph_from_json(g.to_json())
    assert len(again) == len(g)
    assert again.regions == g.regions


def test_plan_returns_one_order_per_squad(mid):
    snap = mid.snapshot(0)
    planner = sa.Planner(mid.graph, "mctscd", seed=3)
    plan = planner.plan(snap, budget_ms=0, iterations=200)
    assert plan["algorithm"] == "mctscd"
    assert [o["squad"] for o in plan["orders"]] == [q["id"] for q in snap["squads"]]
    assert plan["stats"]["iterations"] == 200
    for o in plan["orders"]:
        assert o["order"] in ("move", "attack", "hold", "retreat")
        assert o["target_region"] is None or 0 <= o["target_region"] < len(mid.graph)
    # A capped search with a seed is reproducible, and prepare() changes no capped plan.
    again = sa.Planner(mid.graph, "mctscd", seed=3).plan(snap, budget_ms=0, iterations=200)
    assert again["orders"] == plan["orders"]
    prepared = sa.Planner(mid.graph, "mctscd", seed=3)
    prepared.prepare(snap)
    assert prepared.plan(snap, budget_ms=0, iterations=200)["orders"] == plan["orders"]


def test_snapshot_written_by_hand(mid):
    snap = {
        "frame": 100,
        "squads": [{"id": 7, "units": [{"type": "Terran_Marine", "count": 12, "region": 2},
                                       {"type": "Terran_Medic", "count": 2, "region": 2}]}],
        "own_buildings": [{"type": "Terran_Command_Center", "region": 2}],
        "enemies": [{"type": "Zerg_Zergling", "count": 10, "position": mid.graph.regions[5]["center"]}],
        "own_upgrades": {"Terran_Infantry_Weapons": 1},
    }
    plan = sa.Planner(mid.graph, "negamax").plan(snap, budget_ms=10)
    assert len(plan["orders"]) == 1 and plan["orders"][0]["squad"] == 7


def test_bad_input_raises_named_errors(mid):
    planner = sa.Planner(mid.graph)
    with pytest.raises(sa.InvalidArgument, match="unknown key 'squadz'"):
        planner.plan({"squadz": []})
    with pytest.raises(sa.InvalidArgument, match="Terran_Marine"):  # the suggestion
        planner.plan({"squads": [{"id": 1, "units": [{"type": "Terran_Marin", "region": 0}]}]})
    with pytest.raises(sa.InvalidArgument, match="count"):
        planner.plan({"squads": [{"id": 1, "units": [{"type": "Terran_Marine", "count": 0, "region": 0}]}]})
    with pytest.raises(sa.InvalidArgument, match="budget_ms"):
        planner.plan(mid.snapshot(0), budget_ms=float("nan"))
    with pytest.raises(sa.InvalidArgument, match="has no key"):
        sa.Planner(mid.graph, "negamax:policy=ucb1")
    with pytest.raises(sa.Error):
        sa.load_graph("/nonexistent/nothing.json")
    with pytest.raises(sa.InvalidArgument, match="unknown parameter"):
        sa.analyze_map(FS_MAP, min_region_size=3)
    assert issubclass(sa.ParseError, sa.Error) and issubclass(sa.InvalidArgument, sa.Error)


def test_search_releases_the_gil(mid):
    planner = sa.Planner(mid.graph)
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    time.sleep(0.01)
    before = len(ticks)
    planner.plan(mid.snapshot(0), budget_ms=300)
    during = len(ticks) - before
    stop.set()
    t.join()
    assert during > 20  # the other thread ran while the search did (held GIL: about 0)


def test_fight():
    r = sa.fight("12 Terran_Marine, 4 Terran_Medic", {"Zerg_Zergling": 6})
    assert r["winner"] == "a"
    assert r["survivors"]["b"] == []
    assert sum(s["count"] for s in r["survivors"]["a"]) > 0
    assert r["frames"] > 0
    same = sa.fight([("Terran_Marine", 12), ("Terran_Medic", 4)], [("Zerg_Zergling", 6)])
    assert same == r
    assert sa.fight("Protoss_Zealot", "Protoss_Zealot", model="lanchester")["winner"] == "draw"
    with pytest.raises(sa.InvalidArgument):
        sa.fight("12 Terran_Marine", "", model="decreased")
    with pytest.raises(sa.InvalidArgument, match="combat model"):
        sa.fight("Terran_Marine", "Terran_Marine", model="gaussian")


def test_units():
    units = sa.units()
    marine = sa.unit("Terran_Marine")
    assert marine in units and marine["id"] == 0 and marine["hit_points"] == 40
    assert sa.unit(0) == marine
    assert all(u["is_plannable"] for u in units)
    assert len(sa.units(plannable_only=False)) > len(units)


def test_match_records_and_statistics():
    kw = dict(a="attack-nearest", b="hold", games=6, budget_ms=0, iterations=1, seed=5)
    r = sa.match([SMALL], **kw)
    assert r["games"] == 6 == len(r["records"])
    assert r["a_wins"] + r["b_wins"] + r["draws"] == 6
    assert [s["games"] for s in r["per_scenario"]] == [6]
    assert [(s["a_wins"], s["b_wins"], s["draws"]) for s in r["per_scenario"]] == [(r["a_wins"], r["b_wins"], r["draws"])]
    assert r["pairs"]["pairs"] == 3 and sum(r["pairs"]["counts"]) == 3
    assert [g["game"] for g in r["records"]] == list(range(6))
    assert [g["a_side"] for g in r["records"]] == [0, 1, 0, 1, 0, 1]
    lo, hi = r["ci95"]
    assert lo <= r["score_a"] <= hi
    assert (lo, hi) == sa.wilson_interval(r["a_wins"] + r["draws"] / 2, 6)
    assert r["sprt"]["verdict"] in ("H0", "H1", "continue")
    def outcome(records):  # everything but the wall-clock fields
        return [{k: v for k, v in g.items() if not k.endswith("_us") and "latency" not in k} for g in records]
    assert outcome(sa.match([SMALL], **kw)["records"]) == outcome(r["records"])  # iteration caps: reproducible


def test_statistics_functions():
    lo, hi = sa.wilson_interval(81, 263)  # Newcombe (1998), Table I
    assert round(lo, 4) == 0.2553 and round(hi, 4) == 0.3662
    assert abs(sa.elo_from_score(0.76) - 200.24) < 0.01
    assert abs(sa.score_from_elo(sa.elo_from_score(0.3)) - 0.3) < 1e-12


def test_pictures(mid):
    import xml.etree.ElementTree as ET
    snap = mid.snapshot(0)
    plan = sa.Planner(mid.graph).plan(snap, budget_ms=0, iterations=100, svg=True)
    root = ET.fromstring(plan["svg"])  # well-formed XML
    circles = [e for e in root.iter() if e.get("class") == "squad"]
    assert len(circles) == len(snap["squads"])
    moves = sum(o["order"] in ("move", "retreat") for o in plan["orders"])
    assert len([e for e in root.iter() if e.get("class") == "order-move"]) == moves
    r = sa.match([SMALL], a="attack-nearest", b="hold", games=2, budget_ms=0, iterations=1, svg=True)
    ET.fromstring(r["svg"])
    game = ET.fromstring(r["records"][0]["svg"])
    assert [e.get("class") for e in game.iter() if e.get("class", "").startswith("value-")] == ["value-a", "value-b"]
