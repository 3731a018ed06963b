"""tools/bench_scale.py: a bad option is refused with exit 2 and a sentence; a small table is
generated and planned, and its row says what the plan JSON says."""
import csv
import os
import subprocess
import sys

from conftest import BUILD, TOP, assert_refused, assert_refuses_a_missing_qtree

TOOL = os.path.join(TOP, "tools", "bench_scale.py")
QTREE = os.path.join(BUILD, "qtree")


def run(*args, cwd=None):
    return subprocess.run([sys.executable, TOOL, "--qtree", QTREE, *args], capture_output=True, text=True,
                          timeout=600, cwd=cwd)


def test_bad_options_are_refused_with_exit_2(tmp_path):
    assert_refused(run("--sizes", "4,x"), "--sizes: expected integers separated by commas, got '4,x'")
    assert_refused(run("--time-limit", "0"), "--time-limit: expected a positive number of seconds, got 0.0")
    assert_refuses_a_missing_qtree(TOOL, tmp_path)


def test_a_small_table_is_generated_planned_and_tabled(tmp_path):
    out = tmp_path / "rows.csv"
    r = run("--sizes", "4", "--seeds", "1", "--level", "3", "--dir", str(tmp_path / "tables"), "--csv", str(out))
    assert r.returncode == 0, r.stderr
    assert os.path.exists(tmp_path / "tables" / "gen_n4_l3_s1.yaml")
    rows = list(csv.DictReader(open(out)))
    assert len(rows) == 1
    row = rows[0]
    assert (row["obstacles"], row["mode"], row["level"], row["proven"], row["method"]) == \
        ("4", "kinematic", "3", "True", "sound_bound")
    assert 3 <= int(row["calls"]) <= 20
    assert float(row["peak_mb"]) > 10
    assert row["monotonicity"] == "0"  # a generated table's chain, planned: nothing contradicted
    table = [line.split() for line in r.stdout.splitlines()[1:]]
    assert table[0][:5] == ["4", "kinematic", "1", "1", "1"]
    assert table[0][-1] == "0"  # the violations column
    assert "bench_scale: n=4 seed=1 kinematic: level 3" in r.stderr


def test_the_analysis_counts_every_violation_of_a_small_table(tmp_path):
    out = tmp_path / "rows.csv"
    r = run("--sizes", "4", "--seeds", "1", "--level", "3", "--analyze", "--dir", str(tmp_path / "tables"),
            "--csv", str(out))
    assert r.returncode == 0, r.stderr
    rows = {row["mode"]: row for row in csv.DictReader(open(out))}
    assert set(rows) == {"kinematic", "analysis"}
    analysis = rows["analysis"]
    # the exhaustive analysis finds the plan's level and asks at least the search's questions
    assert (analysis["level"], analysis["proven"], analysis["method"]) == ("3", "True", "exhaustive")
    assert int(analysis["calls"]) >= int(rows["kinematic"]["calls"])
    assert analysis["monotonicity"] == "0"
    assert "kinematic: level 3" in r.stderr and "analysis: level 3" in r.stderr
