"""`pivot export` read back by the tools it is for: the csv module and networkx."""
import collections
import csv
import json
import math

import networkx as nx
import pytest

from conftest import run


@pytest.fixture(scope="module")
def planned(pivot_exe, source, tmp_path_factory):
    out = tmp_path_factory.mktemp("planned")
    run(pivot_exe, "plan", source / "scenes/one_passage.json", "--seed", "1", "--quiet",
        "--out", out / "plan.json", "--trace", out / "trace.json")
    return out


@pytest.fixture(scope="module")
def corridor_motion(pivot_exe, source, tmp_path_factory):
    out = tmp_path_factory.mktemp("motion")
    data = source / "tests/data"
    run(pivot_exe, "motion", data / "corridor.json", data / "corridor_plan.json",
        "--out", out / "motion.json")
    run(pivot_exe, "export", out / "motion.json", "--out", out / "tables")
    return out


def test_trace_roadmaps_load_in_networkx_with_every_node_and_edge(pivot_exe, planned):
    run(pivot_exe, "export", planned / "trace.json", "--out", planned / "roadmaps.graphml")
    g = nx.read_graphml(planned / "roadmaps.graphml")
    trace = json.loads((planned / "trace.json").read_text())
    nodes = collections.Counter()
    edges = collections.Counter()
    for e in trace["events"]:
        if e["type"] == "node":
            nodes[e["roadmap"]] += 1
        elif e["type"] in ("edge", "regrasp"):
            edges[e.get("roadmap", "regrasp")] += 1
    name = lambda d: d["roadmap"] if d["grasp"] < 0 else f"grasp {d['grasp']}"
    assert collections.Counter(name(d) for _, d in g.nodes(data=True)) == nodes
    assert collections.Counter(name(d) for _, _, d in g.edges(data=True)) == edges
    assert g.graph.get("edgedefault", "undirected") == "undirected"

    # A node's attributes are its event's, typed.
    first = next(e for e in trace["events"] if e["type"] == "node" and e["roadmap"] == "object")
    d = g.nodes["object/0"]
    assert d["kind"] == first["kind"]
    assert isinstance(d["x"], float) and math.isclose(d["x"], first["q"][0], abs_tol=1e-9)
    assert isinstance(d["event"], int) and d["index"] == 0
    regrasps = [d for _, _, d in g.edges(data=True) if d["roadmap"] == "regrasp"]
    assert regrasps and all(d["from_grasp"] >= 0 and d["to_grasp"] >= 0 for d in regrasps)
    plain = [d for _, _, d in g.edges(data=True) if d["roadmap"] == "object"]
    assert plain and all(d["from_grasp"] == -1 for d in plain)


def test_trace_prefix_has_the_roadmaps_as_they_stood(pivot_exe, planned):
    run(pivot_exe, "export", planned / "trace.json", "--out", planned / "early.graphml",
        "--events", "200")
    g = nx.read_graphml(planned / "early.graphml")
    assert 0 < g.number_of_nodes() and all(d["event"] < 200 for _, d in g.nodes(data=True))


def test_plan_csv_has_every_sample(pivot_exe, planned):
    run(pivot_exe, "export", planned / "plan.json", "--out", planned / "plan.csv")
    plan = json.loads((planned / "plan.json").read_text())
    with open(planned / "plan.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == sum(len(s["samples"]) for s in plan["segments"])
    types = [r["type"] for r in rows]
    assert "transit" in types and "transfer" in types
    first = plan["segments"][0]["samples"][0]
    assert math.isclose(float(rows[0]["box_x"]), first["object"][0], abs_tol=1e-9)


def test_motion_tables_hold_every_joint_by_name(corridor_motion):
    motion = json.loads((corridor_motion / "motion.json").read_text())
    tables = corridor_motion / "tables"
    with open(tables / "frames.csv", newline="") as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames
        frames = list(reader)
    assert len(frames) == len(motion["frames"])
    for name in motion["joint_names"]:
        assert name in header
    k = len(frames) // 2
    for j, name in enumerate(motion["joint_names"]):
        assert math.isclose(float(frames[k][name]), motion["frames"][k]["q"][j], abs_tol=1e-6)
    assert math.isclose(float(frames[k]["zmp_x"]), motion["frames"][k]["zmp"][0], abs_tol=1e-6)
    assert min(float(r["zmp_margin"]) for r in frames) > 0.0

    with open(tables / "footsteps.csv", newline="") as f:
        steps = list(csv.DictReader(f))
    assert len(steps) == motion["summary"]["steps"]
    assert all(float(s["land_t"]) > float(s["lift_t"]) for s in steps)
    with open(tables / "support.csv", newline="") as f:
        vertices = list(csv.DictReader(f))
    assert {int(v["frame"]) for v in vertices} == set(range(len(frames)))
    with open(tables / "events.csv", newline="") as f:
        events = list(csv.DictReader(f))
    assert [e["detail"] for e in events] == [e["detail"] for e in motion["events"]]
