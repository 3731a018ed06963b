"""tools/dask_scaling.py: bad input is refused with exit 2 and a sentence; on a small scene the
batches it records are the questions the analysis asked (as many as its oracle calls), its
histogram counts every batch, and its predictions are bounded by the worker count."""
import json
import os
import subprocess
import sys

from conftest import BUILD, TOP

TOOL = os.path.join(TOP, "tools", "dask_scaling.py")

SCENE = """name: two
table: {size: [1.1, 1.8], center: [0.45, 0.0], height: 0.7}
robot: {base: [0.0, 0.0]}
target: {name: can, shape: cylinder, radius: 0.03, height: 0.14, position: [0.74, 0.0], place: [0.55, -0.4]}
obstacles:
  - {name: A, shape: cylinder, radius: 0.03, height: 0.14, position: [0.64, 0.0]}
  - {name: B, shape: cylinder, radius: 0.03, height: 0.14, position: [0.70, 0.25]}
relocation_zone:
  slots: [[0.45, 0.5], [0.35, 0.6], [0.35, -0.6]]
"""


def run(*args):
    return subprocess.run([sys.executable, TOOL, "--build", BUILD, *args], capture_output=True, text=True,
                          timeout=600)


def test_bad_input_is_refused_with_exit_2(tmp_path):
    r = run(str(tmp_path / "none.yaml"))
    assert r.returncode == 2
    assert "none.yaml: no such scene file" in r.stderr
    scene = tmp_path / "two.yaml"
    scene.write_text(SCENE)
    r = run(str(scene), "--predict", "8,x")
    assert r.returncode == 2
    assert "--predict: expected integers separated by commas, got '8,x'" in r.stderr
    bad = tmp_path / "bad.yaml"
    bad.write_text(SCENE.replace("radius: 0.03, height: 0.14, position: [0.64", "radius: -1, height: 0.14, position: [0.64"))
    r = run(str(bad))
    assert r.returncode == 2
    assert "bad.yaml:6" in r.stderr


def test_a_small_scene_is_measured_and_predicted(tmp_path):
    scene = tmp_path / "two.yaml"
    scene.write_text(SCENE)
    r = run(str(scene), "--predict", "1,2,8", "--tasks", "50", "--json")
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert report["oracle"] == "kinematic"
    assert 0 < report["per_task_s"] < 1 and 0 < report["latency_s"] < 1
    by_prefix, by_level = report["jobs"]["analysis_by_prefix"], report["jobs"]["analysis_by_level"]
    # A then B, B then A, each alone, the target after each prefix: every question once
    for analysis in (by_prefix, by_level):
        assert analysis["questions"] == analysis["oracle_calls"] >= 3
        assert sum(analysis["histogram"]) == analysis["batches"] >= 2
    assert by_level["oracle_calls"] == by_prefix["oracle_calls"]
    assert by_level["batches"] < by_prefix["batches"]  # a batch per level, not per prefix
    assert "1 worker(s), analysis_by_level" in r.stderr
    for job in report["jobs"].values():
        rows = {p["workers"]: p for p in job["predicted"]}
        assert abs(rows[1]["speedup"] - 1.0) < 1e-9
        for w, p in rows.items():
            assert 0 < p["speedup"] <= p["ideal"] + 1e-9 <= w + 1e-9
