"""tools/grip_sweep.py: bad input is refused with exit 2 and a sentence; the sugar box as an STL
scan at a place and yaw the sweep covers is held by friction and placed, and its table counts
every move it asked."""
import os
import subprocess
import sys

from conftest import BUILD, TOP, assert_refused, assert_refuses_a_missing_qtree

TOOL = os.path.join(TOP, "tools", "grip_sweep.py")
QTREE = os.path.join(BUILD, "qtree")


def run(*args):
    return subprocess.run([sys.executable, TOOL, "--qtree", QTREE, *args], capture_output=True, text=True, timeout=900)


def test_bad_input_is_refused_with_exit_2(tmp_path):
    assert_refused(run("--shapes", "can,bogus"),
                   "--shapes: expected some of can,mustard,sugar,potted,pudding, got 'can,bogus'")
    assert_refuses_a_missing_qtree(TOOL, tmp_path)


def test_the_can_and_the_scanned_sugar_box_are_held(tmp_path):
    r = run("--shapes", "can,sugar", "--stl", "--dir", str(tmp_path))
    assert r.returncode == 0, r.stderr
    rows = {line.split()[0]: line.split()[1] for line in r.stdout.splitlines()[1:]}
    assert rows["can"] == "3/3"
    held, asked = (int(v) for v in rows["sugar"].split("/"))
    assert asked == 12
    assert held == 12
    assert (tmp_path / "sugar.stl").stat().st_size == 84 + 50 * 12 * 36
    assert r.stderr.count("grip_sweep: ") == 15  # progress for each move
