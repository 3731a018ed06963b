"""Tests for the Python module: the API against the CLI, Python oracles, errors, the GIL,
Ctrl-C, lifetimes."""
import gc
import json
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy
import pytest

import qtree
from conftest import BUILD, TOP

QTREE = os.path.join(BUILD, "qtree")
PAPER_N5 = os.path.join(TOP, "scenes", "synthetic", "paper_n5.yaml")
FREE = os.path.join(TOP, "scenes", "free_test.yaml")
SCENARIO1 = os.path.join(TOP, "scenes", "scenario1.yaml")


def cli_json(*args):
    out = subprocess.run([QTREE, *args, "--json"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return out.stdout


def without_timing(text):
    j = json.loads(text)
    j.pop("timing", None)
    return json.dumps(j, sort_keys=False)


@pytest.mark.parametrize("policy", ["search", "heg", "hlrnd", "lrnd", "rnd"])
def test_a_plan_is_the_cli_json_field_for_field(policy):
    mine = qtree.plan(qtree.load_synthetic(PAPER_N5), policy=policy, seed=4, quiet=True)
    theirs = cli_json("plan", "--synthetic", PAPER_N5, "--policy", policy, "--seed", "4", "--quiet")
    assert without_timing(mine.to_json()) == without_timing(theirs)
    assert mine.to_dict()["sequence"] == mine.sequence
    assert mine.sequence[-1] == "T"


def test_the_printed_plan_is_what_qtree_plan_prints():
    mine = qtree.plan(qtree.load_synthetic(PAPER_N5), policy="search", quiet=True)
    out = subprocess.run([QTREE, "plan", "--synthetic", PAPER_N5, "--policy", "search", "--quiet"],
                         capture_output=True, text=True).stdout
    # the wall time on the proof line differs
    assert str(mine).splitlines()[0] == out.splitlines()[0]
    assert mine.optimal is True and mine.oracle_calls == 7


def test_progress_hears_the_search_rounds_the_cli_prints():
    events = []
    quiet = qtree.plan(qtree.load_synthetic(PAPER_N5), policy="search")
    heard = qtree.plan(qtree.load_synthetic(PAPER_N5), policy="search", progress=events.append)
    assert without_timing(heard.to_json()) == without_timing(quiet.to_json())  # telling changes nothing
    rounds = [e for e in events if e.stage == "search" and not e.done]
    assert [e.round for e in rounds] == list(range(0, heard.rounds + 1))  # one per round, in order
    assert rounds[-1].oracle_calls <= heard.oracle_calls
    assert events[-1].done and events[-1].oracle_calls == heard.oracle_calls == 7
    # each event's line is the one qtree plan prints on stderr, wall time aside
    err = subprocess.run([QTREE, "plan", "--synthetic", PAPER_N5, "--policy", "search"],
                         capture_output=True, text=True).stderr.splitlines()
    strip = lambda line: line.rsplit(" ", 2)[0]  # noqa: E731
    assert [strip(e.text) for e in events] == [strip(line) for line in err[: len(events)]]


def test_progress_hears_a_trainings_episodes_and_a_bar_draws_them():
    events = []
    r = qtree.plan(qtree.load_synthetic(PAPER_N5), policy="heg", seed=3, progress=events.append)
    episodes = [e.episode for e in events if e.stage == "training"]
    assert episodes and episodes == sorted(episodes) and episodes[-1] <= r.episodes
    assert all(0.0 <= e.epsilon <= 1.0 for e in events if e.stage == "training")
    import io
    stream = io.StringIO()
    qtree.plan(qtree.load_synthetic(PAPER_N5), policy="search", progress=qtree.ProgressBar(stream))
    text = stream.getvalue()
    assert "\r" in text and "round" in text and text.endswith("\n")
    with pytest.raises(TypeError, match="progress"):
        qtree.plan(qtree.load_synthetic(PAPER_N5), progress=3)


def test_in_a_notebook_a_plan_shows_its_search_as_svg_and_an_answer_its_verdict():
    plan = qtree.plan(qtree.load_synthetic(PAPER_N5), policy="search")
    assert plan.tree_dot.startswith("digraph") and "T" in plan.tree_dot
    html = plan._repr_html_()
    assert "<svg" in html and "</svg>" in html  # Graphviz laid the search out
    assert " &rarr; ".join(plan.sequence) in html and "proven optimal" in html
    trained = qtree.plan(qtree.load_synthetic(PAPER_N5), policy="heg", seed=2)
    assert "<svg" in trained._repr_html_()  # the learned Q-Tree
    answer = qtree.Scene.load(FREE).relocate("target", after=[], no_physics=True)
    assert not answer.feasible
    shown = answer._repr_html_()
    assert "refused" in shown and all(" + ".join(b) in shown for b in answer.blockers)
    analysis = qtree.analyze(qtree.load_synthetic(PAPER_N5))
    assert " &rarr; ".join(analysis.optimal) in analysis._repr_html_()


def test_an_error_in_progress_reaches_the_caller():
    def fail(event):
        raise RuntimeError("progress refused")
    with pytest.raises(RuntimeError, match="progress refused"):
        qtree.plan(qtree.load_synthetic(PAPER_N5), policy="search", progress=fail)


def test_a_relocation_is_the_cli_json_and_carries_arrays():
    scene = qtree.Scene.load(FREE)
    a = scene.relocate("B", no_physics=True)
    theirs = cli_json("relocate", FREE, "--object", "B", "--no-physics")
    assert without_timing(a.to_json()) == without_timing(theirs)
    assert a.feasible and a.reason == ""
    assert a.ways_closed == json.loads(theirs)["ways_closed"] == 2  # the first slot closes two ways
    # nothing executed: the joint path the STPIK check took, from home to home, at the check's
    # rate (250 Hz) within the published joint speeds (36 deg/s for joints 1-4, 48 for 5-7)
    q = a.trajectory
    assert isinstance(q, numpy.ndarray) and q.shape[1] == 7 and q.shape[0] == json.loads(theirs)["trajectory_steps"] > 500
    assert numpy.abs(q[0] - q[-1]).max() < 1e-3
    speed = numpy.radians([36, 36, 36, 36, 48, 48, 48]) / 250.0
    assert (numpy.abs(numpy.diff(q, axis=0)) <= speed * 1.001 + 1e-9).all()
    refused = scene.relocate(scene.target, no_physics=True)
    assert not refused.feasible and ["B"] in refused.blockers
    assert refused.ways_closed is None
    assert refused.refused_at in (qtree.Stage.planning, qtree.Stage.stpik_check)
    assert refused.to_dict()["refused_at"] == refused.refused_at.name


def test_an_analysis_counts_as_the_cli_does():
    mine = qtree.analyze(qtree.load_synthetic(PAPER_N5), quiet=True)
    assert mine.to_json() == cli_json("analyze", "--synthetic", PAPER_N5).rstrip("\n")
    assert mine.feasible_sequences == 10 and mine.optimal_level == 4


def test_a_python_oracle_plans_under_every_policy():
    asked = []

    def ask(obj, prefix):
        asked.append((obj, tuple(prefix)))
        if obj == "T":
            return {"feasible": "B" in prefix, "reason": "occluded", "blockers": [["B"]]}
        if obj == "B":
            return qtree.Answer("A" in prefix, "occluded", [["A"]])
        return True

    oracle = qtree.Oracle(ask, ["A", "B", "C"], "T", name="chain")
    best = qtree.plan(oracle, policy="search", quiet=True)
    assert best.sequence == ["A", "B", "T"] and best.optimal is True
    assert best.oracle_calls == len(asked)
    for policy in ("heg", "hlrnd", "lrnd", "bheg"):
        r = qtree.plan(oracle, policy=policy, seed=2, quiet=True)
        assert r.found and r.sequence == ["A", "B", "T"], policy
    assert len(set(asked)) == len(asked)  # the oracle's cache: never the same question twice


def test_an_error_in_the_python_oracle_reaches_the_caller():
    def ask(obj, prefix):
        raise RuntimeError("the robot is off")

    with pytest.raises(RuntimeError, match="the robot is off"):
        qtree.plan(qtree.Oracle(ask, ["A"], "T"), policy="search", quiet=True)
    with pytest.raises(qtree.SceneError, match="expected a bool"):
        qtree.plan(qtree.Oracle(lambda o, p: 3, ["A"], "T"), policy="search", quiet=True)


def test_bad_scenes_raise_scene_error_with_their_lines(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\ntable: {size: [1, 1], height: 0.7}\ntarget: {radius: -1}\n")
    with pytest.raises(qtree.SceneError) as e:
        qtree.Scene.load(bad)
    assert str(bad) in str(e.value)
    assert e.value.problems and all(p[0] == str(bad) for p in e.value.problems)
    assert any(p[1] > 0 for p in e.value.problems)
    with pytest.raises(qtree.SceneError, match="YAML syntax error"):
        qtree.Scene.from_string("a: [1, 2\n", "inline.yaml")
    with pytest.raises(qtree.SceneError):
        qtree.Scene.load(tmp_path / "missing.yaml")
    with pytest.raises(qtree.SceneError, match="^keyword policy: expected rnd") as e:
        qtree.plan(qtree.load_synthetic(PAPER_N5), policy="greedy")
    assert "--" not in str(e.value)  # named as the caller wrote it, not as a flag
    with pytest.raises(qtree.SceneError, match="^keyword max_episodes: expected at least 1$"):
        qtree.plan(qtree.load_synthetic(PAPER_N5), policy="heg", max_episodes=0)
    with pytest.raises(TypeError, match="polcy"):
        qtree.plan(qtree.load_synthetic(PAPER_N5), polcy="search")
    with pytest.raises(qtree.SceneError, match="no object named"):
        qtree.Scene.load(FREE).relocate("nosuch", no_physics=True)


def test_a_second_thread_runs_while_a_plan_runs():
    scene = qtree.Scene.load(FREE)
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    t = threading.Thread(target=tick)
    t.start()
    start = time.monotonic()
    answer = scene.relocate("B", record_fps=10)  # about a second of physics, the GIL released
    end = time.monotonic()
    done.set()
    t.join()
    assert answer.feasible and answer.grip is not None and answer.grip.slip_mm < 5.0
    # the executed joint path and the recorded motion as arrays
    assert answer.trajectory.shape[1] == 7 and answer.trajectory.shape[0] == answer.to_dict()["trajectory_steps"] > 100
    frames = answer.motion.frames
    assert frames.shape == (len(answer.motion.times), len(answer.motion.qpos_index)) and frames.shape[0] > 10
    assert answer.motion.phases[0] == "approach" and answer.motion.phases[-1] == "home"
    # each quantity the verdict read, beside its limit, as the JSON gives it
    margins = answer.margins
    as_json = answer.to_dict()["margins"]
    assert list(margins) == list(as_json) and "slip_mm" in margins and "place_error_mm" in margins
    for name, m in margins.items():
        assert m.name == name and m.value == pytest.approx(as_json[name]["value"], abs=1e-3)
        assert m.limit == as_json[name].get("limit", as_json[name].get("at_least"))
        assert m.at_least == ("at_least" in as_json[name])
    assert margins["slip_mm"].value == pytest.approx(answer.grip.slip_mm, abs=0.06) and margins["slip_mm"].headroom > 0.5
    assert answer.adjudicated is False and "slip_mm=" in repr(margins["slip_mm"])
    during = [x for x in ticks if start < x < end]
    assert len(during) >= 0.5 * (end - start) / 0.01 * 0.5  # ticked through the call


def test_ctrl_c_raises_keyboard_interrupt_and_keeps_the_cache(tmp_path):
    cache = tmp_path / "cache.json"
    script = textwrap.dedent(f"""
        import sys, qtree
        scene = qtree.Scene.load({SCENARIO1!r})
        print("started", flush=True)
        try:
            qtree.analyze(scene, cache={str(cache)!r})  # a minute of physics
        except KeyboardInterrupt:
            print("interrupted")
            sys.exit(5)
    """)
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "started"
    time.sleep(3.0)  # inside the analysis by now, some answers computed
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 5, err
    assert "interrupted" in out
    saved = json.loads(cache.read_text())  # whole, not half written
    assert saved["format"] == "qtree-oracle-cache" and len(saved["answers"]) > 0


def test_objects_hold_what_they_need():
    scene = qtree.Scene.load(FREE)
    problem = qtree.Problem.of_scene(scene._native)
    del scene
    gc.collect()
    r = qtree.plan(problem, policy="search", no_physics=True, quiet=True)
    assert r.sequence == ["B", "target"]
    oracle = qtree.Oracle(lambda o, p: True, ["A"], "T")
    problem = qtree.Problem.of_oracle(oracle)
    del oracle
    gc.collect()
    assert qtree.plan(problem, policy="search", quiet=True).sequence == ["T"]


def test_options_are_keywords_with_the_cpp_defaults():
    o = qtree.PlanOptions()
    assert o.policy == "search" and o.max_episodes == 5000 and o.seed == 1
    assert "no_physics" in qtree.PlanOptions.fields and "runs" in qtree.BenchOptions.fields
    assert json.loads(o.to_json())["beta"] == 1e-3


def test_every_field_is_an_attribute_and_reads_as_the_json_does():
    """Each result's one field list (C++ Fields) is bound whole: every field an attribute of its
    class, typed (not read back from the JSON), and each key of the JSON reads the same."""
    native = qtree._qtree
    classes = [native.PlanResult, native.PlanResult.Refusal, native.PlanStep, native.AnalysisResult,
               native.RelocationAnswer, native.Grip, native.Timing, native.Motion, native.Margin,
               native.RenderResult, native.RunResult, native.SceneReport, native.RestingObject]
    for cls in classes:
        missing = [f for f in cls.fields if f not in dir(cls)]
        assert cls.fields and not missing, (cls.__name__, missing)
    assert len(native.PlanResult.fields) == 42 and "physics_audit_calls" in native.PlanResult.fields
    assert "arm" in native.PlanResult.fields and "robust_plan_held" in native.PlanResult.fields
    assert native.Timing.fields == ("grasps", "planning", "stpik_check", "physics", "total", "simulated")
    r = qtree.plan(qtree.load_synthetic(PAPER_N5), policy="search", quiet=True)
    d = r.to_dict()
    for key, value in d.items():
        if key not in ("certificate", "optimal", "refused"):
            assert getattr(r, key) == value, key
    assert r.refused and [(x.prefix, x.object, x.reason) for x in r.refused] == [
        (x["after"], x["object"], x["reason"]) for x in d["refused"]]
    assert r.certificate.proven == d["certificate"]["proven"] and r.seconds == d["timing"]["search_seconds"]
    a = qtree.analyze(qtree.load_synthetic(PAPER_N5), quiet=True)
    assert a.xi_over_xi_t == pytest.approx(10 / 325) and a.source == PAPER_N5 and a.oracle == "synthetic"
    assert a.feasible_sequences == 10 and a.obstacles == 5 and a.certificate.proven
    with pytest.raises(AttributeError):
        r.no_such_field


def test_a_lazy_training_explores_on_the_kinematic_layer_and_executes_its_sequence():
    r = qtree.plan(qtree.Scene.load(FREE), policy="heg", seed=2, lazy=True, quiet=True)
    assert r.sequence == ["B", "target"] and r.optimal is True
    lazy = r.to_dict()["lazy"]
    assert lazy["trainings"] == 1 and not lazy["physics_refusals"]
    assert lazy["physics_calls"] <= 3 < lazy["kinematic_calls"] + 1  # the moves (and an audit) in physics
    with pytest.raises(qtree.SceneError, match="^keyword lazy: "):
        qtree.plan(qtree.Scene.load(FREE), policy="search", lazy=True)  # "keyword lazy: ..."


def test_a_scene_check_is_the_cli_json_object_for_object():
    """qtree.check reports what `qtree scene check --json` does, how far each mesh was stood on
    the hull face it rests on included (0 for the bundled meshes, whose bases are flat)."""
    mesh_test = os.path.join(TOP, "scenes", "mesh_test.yaml")
    report = qtree.check(qtree.Scene.load(mesh_test))
    cli = json.loads(cli_json("scene", "check", mesh_test))
    assert [o.name for o in report.objects] == [o["name"] for o in cli["objects"]]
    for o, c in zip(report.objects, cli["objects"]):
        assert o.levelled_deg == c["levelled_deg"] == 0.0
        assert o.tilt_deg == pytest.approx(c["tilt_deg"], abs=1e-9)
        assert o.tilt_deg < 2.0


def test_a_scene_naming_the_panda_is_planned_for_it_as_the_cli_plans_it():
    panda = os.path.join(TOP, "scenes", "panda_scenario1.yaml")
    plan = qtree.plan(qtree.Scene.load(panda), policy="search", no_physics=True, quiet=True)
    assert plan.arm == "panda"
    assert plan.sequence == ["O3", "O5", "O4", "target"]
    assert without_timing(plan.to_json()) == without_timing(cli_json("plan", panda, "--no-physics", "--quiet"))
    jaco = qtree.plan(qtree.Scene.load(SCENARIO1), policy="search", no_physics=True, quiet=True)
    assert jaco.arm == ""  # the default arm: the plan's JSON as before arms were described
    assert "arm" not in json.loads(jaco.to_json())


def test_a_scene_naming_a_users_own_arm_is_planned_and_verified_in_physics():
    # tests/arms/ur5e: a 6-joint arm described from mjcf/README.md alone, named by its description
    table = os.path.join(TOP, "tests", "arms", "ur5e", "ur5e_table.yaml")
    plan = qtree.plan(qtree.Scene.load(table), policy="search", quiet=True)
    assert plan.arm == "ur5e"
    assert plan.sequence == ["B", "target"]
    assert plan.optimal is True
    assert plan.physics_calls == 2
    assert without_timing(plan.to_json()) == without_timing(cli_json("plan", table, "--quiet"))
    # its executed joint path has a column per joint it has
    answer = qtree.Scene.load(table).relocate("B")
    assert answer.feasible and answer.trajectory.shape[1] == 6 and answer.trajectory.shape[0] > 100


def test_a_plan_judged_in_perturbed_worlds_reads_as_the_cli_prints_it():
    free = os.path.join(TOP, "scenes", "free_test.yaml")
    plan = qtree.plan(qtree.Scene.load(free), policy="search", robust=2, quiet=True)
    assert plan.robust_worlds == 2 and plan.world_seed == 1
    assert [s.robust_worlds for s in plan.steps][0] == 2
    assert all(len(s.robust_failures) == s.robust_worlds - s.robust_held for s in plan.steps)
    assert without_timing(plan.to_json()) == without_timing(cli_json("plan", free, "--robust", "2", "--quiet"))


def test_execute_replans_a_move_refused_in_reality_as_the_cli_does():
    fragile = os.path.join(TOP, "scenes", "fragile.yaml")
    record = qtree.execute(qtree.Scene.load(fragile), world_seed=2)
    assert record.reached
    assert record.plans == [["B", "target"], ["N", "B", "target"]]
    assert not record.moves[0]["held"] and record.moves[0]["reason"] == "occluded"
    r = subprocess.run([QTREE, "execute", fragile, "--world-seed", "2", "--json", "--quiet"], capture_output=True,
                       text=True, check=True)
    assert json.loads(record.to_json()) == json.loads(r.stdout)


def test_export_trajectory_writes_the_files_the_cli_writes(tmp_path):
    free = os.path.join(TOP, "scenes", "free_test.yaml")
    scene = qtree.Scene.load(free)
    plan = qtree.plan(scene)
    plan_file = tmp_path / "plan.json"
    plan_file.write_text(plan.to_json())
    r = qtree.export_trajectory(scene, plan_file, tmp_path / "py", rate=20)
    assert r.moves == len(plan.sequence) and r.samples > 100
    subprocess.run([QTREE, "export", free, "--plan", str(plan_file), "--trajectory", "--rate", "20", "-o",
                    str(tmp_path / "cli")], capture_output=True, check=True)
    for name in ("trajectory.json", "trajectory.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    data = json.loads((tmp_path / "py" / "trajectory.json").read_text())
    assert data["rate"] == 20 and [m["object"] for m in data["moves"]] == plan.sequence
    with pytest.raises(qtree.SceneError):
        qtree.export_trajectory(scene, plan_file, tmp_path / "bad", rate=0)
    assert not (tmp_path / "bad").exists()
    missing = subprocess.run([QTREE, "export", free, "--plan", str(plan_file), "-o", str(tmp_path / "none")],
                             capture_output=True, text=True)
    assert missing.returncode == 2 and "--trajectory" in missing.stderr


def test_the_main_job_judges_its_plan_in_perturbed_worlds_as_plan_robust_does(tmp_path):
    free = os.path.join(TOP, "scenes", "free_test.yaml")
    ran = qtree.run(qtree.Scene.load(free), tmp_path / "run")  # one world by default
    assert ran.plan.sequence == ["B", "target"]
    assert ran.plan.robust_worlds == 1 and [s.robust_worlds for s in ran.plan.steps] == [1, 1]
    assert "robust: in 1 perturbed world (seed 1)" in str(ran)
    written = json.loads((tmp_path / "run" / "plan_result.json").read_text())
    planned = json.loads(cli_json("plan", free, "--robust", "1", "--quiet"))
    assert written["robust"] == planned["robust"]
    assert [s["robust"] for s in written["steps"]] == [s["robust"] for s in planned["steps"]]
    assert "<h2>Robustness</h2>" in (tmp_path / "run" / "index.html").read_text()
    none = qtree.run(qtree.Scene.load(free), tmp_path / "none", robust=0)
    assert none.plan.robust_worlds == 0 and all(s.robust_worlds == 0 for s in none.plan.steps)
    with pytest.raises(qtree.SceneError, match="robust: expected 0"):
        qtree.run(qtree.Scene.load(free), tmp_path / "bad", robust=-1)
