"""`pivot bench --shard K/N` and `pivot bench merge`: merged shards are one run, timings apart;
the OMPL log reads as ompl_benchmark_statistics.py reads it."""
import json

import pytest

from conftest import run

TIMINGS = {"time_s", "wall_s", "phase_time_s", "started", "total_s"}


def without_timings(doc):
    if isinstance(doc, dict):
        return {k: without_timings(v) for k, v in doc.items() if k not in TIMINGS}
    if isinstance(doc, list):
        return [without_timings(v) for v in doc]
    return doc


@pytest.fixture(scope="module")
def benches(pivot_exe, source, tmp_path_factory):
    out = tmp_path_factory.mktemp("bench")
    scenes = [source / "scenes/open_room.json", source / "scenes/one_passage.json"]
    run(pivot_exe, "bench", *scenes, "--runs", "4", "--json", out / "whole.json",
        "--ompl-log", out / "whole.log")
    for k in (1, 2, 3):
        run(pivot_exe, "bench", *scenes, "--runs", "4", "--shard", f"{k}/3",
            "--json", out / f"shard{k}.json")
    return out


def test_merged_shards_equal_one_run_apart_from_timings(pivot_exe, benches):
    shards = [json.loads((benches / f"shard{k}.json").read_text()) for k in (1, 2, 3)]
    # Each shard holds a share of the runs, none twice.
    counts = [sum(len(s["runs"]) for s in shard["scenes"]) for shard in shards]
    assert sum(counts) == 8 and all(c > 0 for c in counts)
    summary = run(pivot_exe, "bench", "merge", benches / "shard3.json", benches / "shard1.json",
                  benches / "shard2.json", "--json", benches / "merged.json",
                  "--ompl-log", benches / "merged.log")
    assert "open_room (full, 4 runs" in summary and "one_passage (full, 4 runs" in summary
    whole = json.loads((benches / "whole.json").read_text())
    merged = json.loads((benches / "merged.json").read_text())
    assert "shard" not in merged
    assert without_timings(merged) == without_timings(whole)
    assert [r["seed"] for r in merged["scenes"][1]["runs"]] == [1, 2, 3, 4]


def test_merge_refuses_a_missing_or_repeated_shard(pivot_exe, benches):
    import subprocess
    r = subprocess.run([pivot_exe, "bench", "merge", benches / "shard1.json", benches / "shard2.json"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "shard 3/3 is missing" in r.stderr
    r = subprocess.run([pivot_exe, "bench", "merge", benches / "shard1.json", benches / "shard1.json",
                        benches / "shard2.json"], capture_output=True, text=True)
    assert r.returncode == 2 and "shard 1/3 is given twice" in r.stderr


def read_ompl_log(path):
    """The log as OMPL's ompl_benchmark_statistics.py walks it: header, enums, planners with
    typed properties, one '; '-separated line of values per run."""
    lines = iter(path.read_text().splitlines())
    assert next(lines).startswith("Pivot version ")
    assert next(lines).startswith("Experiment ")
    for _ in range(int(next(lines).split()[0])):  # experiment properties
        next(lines)
    assert next(lines).startswith("Running on ")
    assert next(lines).startswith("Starting at ")
    for _ in range(2):  # setup and CPU info blocks
        assert next(lines) == "<<<|"
        while next(lines) != "|>>>":
            pass
    for _ in range(5):  # seed, time limit, memory limit, runs, total time
        float(next(lines).split()[0])
    enums = {}
    for _ in range(int(next(lines).split()[0])):
        name, *values = next(lines).split("|")
        enums[name] = values
    planners = {}
    for _ in range(int(next(lines).split()[0])):
        name = next(lines)
        for _ in range(int(next(lines).split()[0])):  # common properties
            next(lines)
        props = []
        for _ in range(int(next(lines).split()[0])):
            *words, kind = next(lines).split()
            assert kind in ("REAL", "INTEGER", "BOOLEAN", "ENUM", "STRING")
            props.append(("_".join(words), kind))
        runs = []
        for _ in range(int(next(lines).split()[0])):
            values = next(lines).split("; ")[:-1]
            assert len(values) == len(props), name
            runs.append({p: (None if v == "" else float(v)) for (p, _), v in zip(props, values)})
        assert next(lines) == "."
        planners[name] = (dict(props), runs)
    return enums, planners


def test_ompl_log_carries_typed_properties(benches):
    enums, planners = read_ompl_log(benches / "whole.log")
    assert enums["status"] == ["solved", "failed", "timeout"]
    assert "rule" in enums["visibility_end"]
    props, runs = planners["pivot_full_one_passage"]
    assert props["regrasps"] == "INTEGER" and props["critical_configurations"] == "INTEGER"
    assert props["visibility_time"] == "REAL" and props["visibility_end"] == "ENUM"
    assert len(runs) == 4 and all(r["regrasps"] == 1 for r in runs)
    assert all(r["critical_configurations"] > 0 and r["visibility_time"] > 0 for r in runs)
    merged_enums, merged = read_ompl_log(benches / "merged.log")
    assert merged.keys() == planners.keys()
