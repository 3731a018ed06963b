"""tools/bench_robust.py: a bad option is refused with exit 2 and a sentence; one reality world of
the fragile scene, open loop and with replanning: the table and the CSV say what execute did."""
import csv
import os
import subprocess
import sys

from conftest import BUILD, TOP, assert_refused, assert_refuses_a_missing_qtree

TOOL = os.path.join(TOP, "tools", "bench_robust.py")
QTREE = os.path.join(BUILD, "qtree")
FRAGILE = os.path.join(TOP, "scenes", "fragile.yaml")


def run(*args):
    return subprocess.run([sys.executable, TOOL, "--qtree", QTREE, *args], capture_output=True, text=True,
                          timeout=600)


def test_bad_options_are_refused_with_exit_2(tmp_path):
    assert_refused(run("--scenes", FRAGILE, "--modes", "nominal,often"), "--modes: 'often' is not one of")
    assert_refused(run("--scenes", FRAGILE, "--seeds", "3-1"), "--seeds: expected 1 <= FIRST <= LAST, got '3-1'")
    assert_refused(run("--scenes", str(tmp_path / "none.yaml")), "--scenes: no such file")
    assert_refused(run("--seeds", "1"), "no scenes: give --scenes or --generate")
    assert_refuses_a_missing_qtree(TOOL, tmp_path)


def test_the_nominal_plan_fails_open_loop_and_replanning_recovers(tmp_path):
    out = tmp_path / "runs.csv"
    r = run("--scenes", FRAGILE, "--seeds", "2", "--modes", "nominal,nominal+replan", "--dir", str(tmp_path / "w"),
            "--csv", str(out))
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(out)))
    assert [(x["mode"], x["reached"]) for x in rows] == [("nominal", "False"), ("nominal+replan", "True")]
    assert rows[0]["why"] == "the table deviated from the plan (open loop: no replan)"
    assert rows[1]["replans"] == "1" and rows[1]["relocations"] == "3"
    assert all(x["sequence_exists"] == "True" for x in rows)
    assert "| fragile.yaml | 1/1 | 0/1 (0/1 possible)" in r.stdout
    assert "1/1 (1/1 possible); 3.0 moves" in r.stdout
