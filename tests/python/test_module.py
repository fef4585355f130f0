"""The Python module `pivot`: the same scenes, plans, traces, motions and pictures as the
command line, as NumPy arrays, with the command line's messages as exceptions."""
import json
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from conftest import run

if os.environ.get("PIVOT_PYTHON_MODULE") != "ON":
    pytest.skip("SKIPPED LOUDLY: Pivot was built without its Python module (PIVOT_PYTHON=OFF, "
                "as in sanitizer builds)", allow_module_level=True)
import pivot  # noqa: E402


@pytest.fixture(scope="module")
def one_passage(source):
    return pivot.load_scene(str(source / "scenes/one_passage.json"))


@pytest.fixture(scope="module")
def planned(one_passage):
    return pivot.plan(one_passage, seed=1)


@pytest.fixture(scope="module")
def corridor(source):
    scene = pivot.load_scene(str(source / "tests/data/corridor.json"))
    plan = pivot.load_plan(str(source / "tests/data/corridor_plan.json"))
    return scene, plan


@pytest.fixture(scope="module")
def corridor_motion(corridor):
    return pivot.make_motion(*corridor)


def test_bad_input_raises_the_command_lines_message(pivot_exe, source, tmp_path):
    with pytest.raises(pivot.InputError, match="cannot open file"):
        pivot.load_scene(str(tmp_path / "missing.json"))
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "pivot-scene/1", "bounds": [0, 0, 5]}')
    r = subprocess.run([pivot_exe, "check", bad], capture_output=True, text=True)
    with pytest.raises(pivot.InputError) as e:
        pivot.load_scene(str(bad))
    assert str(e.value) in r.stderr
    assert issubclass(pivot.InputError, ValueError)


def test_scene_edits_are_checked_saved_and_planned(one_passage, tmp_path):
    scene = one_passage.copy()
    assert scene.check() == []
    # A box dropped on the goal: the scene is refused as `pivot check` refuses it.
    gx, gy, _ = scene.goal
    scene.add_box("crate", (gx, gy), (0.4, 0.4), height=0.8)
    problems = [p for p in scene.check() if p["error"]]
    assert problems and "collides with 'crate'" in problems[0]["message"]
    with pytest.raises(pivot.InputError, match="crate"):
        pivot.plan(scene)
    with pytest.raises(pivot.InputError, match="already has an obstacle named 'crate'"):
        scene.add_box("crate", (1, 1), (0.1, 0.1))
    scene.move_obstacle("crate", 8.5, 5.5)
    assert scene.check() == []
    saved = tmp_path / "edited.json"
    scene.save(str(saved))
    doc = json.loads(saved.read_text())
    crate = next(o for o in doc["obstacles"] if o["name"] == "crate")
    assert crate["box"]["center"] == [8.5, 5.5]
    back = pivot.load_scene(str(saved))
    assert len(back.obstacles) == len(one_passage.obstacles) + 1
    back.remove_obstacle("crate")
    assert len(back.obstacles) == len(one_passage.obstacles)
    with pytest.raises(pivot.InputError, match="no obstacle named 'crate'"):
        back.remove_obstacle("crate")
    with pytest.raises(pivot.InputError, match="goal"):
        back.goal = (float("nan"), 0.0, 0.0)


def test_plan_is_the_command_lines_plan(pivot_exe, source, one_passage, planned, tmp_path):
    assert planned.solved and planned.regrasps == 1
    cli = tmp_path / "cli.plan.json"
    run(pivot_exe, "plan", source / "scenes/one_passage.json", "--seed", "1", "--quiet",
        "--out", cli)
    doc = json.loads(cli.read_text())
    samples = planned.samples()
    ours = samples["object"]
    theirs = np.array([s["object"] for seg in doc["segments"] for s in seg["samples"]])
    assert ours.shape == theirs.shape
    assert np.abs(ours - theirs).max() < 1e-12
    assert [s["type"] for s in planned.segments] == [s["type"] for s in doc["segments"]]
    report = pivot.validate(one_passage, planned)
    assert report["valid"] and report["transits"] == 1
    assert np.isnan(planned.segments[1]["edge"]).all()
    again = pivot.plan(one_passage, seed=1)
    assert np.array_equal(again.samples()["robot"], samples["robot"])


def test_methods_and_settings_by_name(one_passage):
    known = pivot.methods()
    assert "paper" in known["methods"] and "walk-round" in known["additions"]
    with pytest.raises(pivot.InputError, match="the planners are full, paper"):
        pivot.plan(one_passage, method="nope")
    with pytest.raises(pivot.InputError, match="unknown addition 'nope'"):
        pivot.plan(one_passage, without=["nope"])
    quick = pivot.plan(one_passage, seed=2, without=["drop-regrasps"], optimize=False,
                       trace=False, time_limit=30)
    assert quick.trace is None and quick.stats["without"] == ["drop-regrasps"]


def test_trace_steps_and_replays(planned, tmp_path):
    trace = planned.trace
    f = tmp_path / "t.json"
    trace.save(str(f))
    back = pivot.load_trace(str(f))
    assert len(back) == len(trace) == planned.stats["trace_events"]  # the optimizer's too
    assert back.event(len(back) - 1) == trace.event(len(trace) - 1)
    assert trace.event(0)["type"] == "phase"
    state = trace.replay()
    assert state.roadmap("object")["nodes"].shape == (planned.stats["object_nodes"], 3)
    walk = state.roadmap("walk")
    assert walk["edges"].shape == (planned.stats["walk_edges"], 2)
    assert walk["edges"].max() < walk["nodes"].shape[0]
    cursor = trace.cursor()
    assert cursor.current is None
    assert cursor.next("critical") and cursor.current["kind"] == "critical"
    at = cursor.count
    assert cursor.step() and cursor.count == at + 1
    assert cursor.back() and cursor.count == at
    assert cursor.next("solution") and cursor.state.solved
    with pytest.raises(IndexError):
        trace.event(len(trace))
    with pytest.raises(pivot.InputError, match="the roadmaps are object"):
        state.roadmap("nope")


def test_motion_arrays_and_contacts(corridor_motion):
    m = corridor_motion
    n = len(m.t)
    assert m.q.shape == (n, len(m.joint_names)) and m.base.shape == (n, 7)
    assert m.com.shape == (n, 3) and m.zmp.shape == (n, 2) and len(m.support) == n
    assert np.allclose(m.joint(m.joint_names[5]), m.q[:, 5])
    lower, upper = m.joint_limits
    assert (m.q >= lower - 1e-6).all() and (m.q <= upper + 1e-6).all()
    assert len(m.footsteps["foot"]) == m.summary["steps"]
    assert abs(m.zmp_margin.min() - m.summary["min_zmp_margin_m"]) < 1e-3
    assert m.support_polygon(0).shape[1] == 2


def test_motion_refuses_a_plan_the_scene_no_longer_allows(corridor):
    scene, plan = corridor
    blocked = scene.copy()
    x, y, _ = plan.segments[0]["object"][len(plan.segments[0]["object"]) // 2]
    blocked.add_box("post", (x, y), (0.1, 0.1))
    with pytest.raises(pivot.MotionError, match="cannot be executed: not valid"):
        pivot.make_motion(blocked, plan)


def test_the_gil_is_released_while_moving(corridor):
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    thread = threading.Thread(target=tick)
    thread.start()
    t0 = time.monotonic()
    pivot.make_motion(*corridor)
    t1 = time.monotonic()
    done.set()
    thread.join()
    # Held, the GIL would let the other thread run only before and after the call.
    assert sum(t0 + 0.2 < t < t1 - 0.2 for t in ticks) > 10


def test_motion_file_round_trip(corridor_motion, tmp_path):
    f = tmp_path / "m.json"
    corridor_motion.save(str(f))
    back = pivot.load_motion(str(f))
    assert np.abs(back.q - corridor_motion.q).max() < 1e-6


def test_render_draws_what_it_is_given(one_passage, planned):
    bare = pivot.render(one_passage, size=(320, 200))
    assert bare.shape == (200, 320, 4) and bare.dtype == np.uint8
    with_plan = pivot.render(one_passage, plan=planned, size=(320, 200))
    assert (with_plan != bare).any(axis=2).sum() > 100
    early = pivot.render(one_passage, trace=planned.trace, events=0, size=(320, 200))
    late = pivot.render(one_passage, trace=planned.trace, size=(320, 200))
    assert (late != early).any(axis=2).sum() > (with_plan != bare).any(axis=2).sum()
    with pytest.raises(pivot.InputError, match="camera"):
        pivot.render(one_passage, camera="side")


def test_example_plans_moves_and_plots(pivot_exe, source, tmp_path):
    bench = tmp_path / "bench.json"
    run(pivot_exe, "bench", source / "scenes/open_room.json", "--runs", "2", "--json", bench)
    r = subprocess.run([sys.executable, source / "examples/plan_move_plot.py",
                        source / "scenes/open_room.json", "--out", tmp_path, "--bench", bench],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "open_room: solved with 0 regrasps" in r.stdout
    for name in ("scene.png", "zmp_top.png", "com_zmp.png", "joints.png", "bench.png"):
        assert (tmp_path / name).stat().st_size > 10000, name
