"""The module under test is the build tree's (build/python), the executable build/qtree."""
import os
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("QTREE_BUILD", os.path.join(TOP, "build"))
sys.path.insert(0, os.path.join(BUILD, "python"))
os.environ["PYTHONPATH"] = os.path.join(BUILD, "python") + os.pathsep + os.environ.get("PYTHONPATH", "")


def assert_refused(result, sentence):
    """A tool's refusal of bad input: exit code 2 and the sentence on stderr."""
    assert result.returncode == 2, result.stderr
    assert sentence in result.stderr


def assert_refuses_a_missing_qtree(tool, tmp_path):
    """A tool given --qtree that is not an executable says so and exits 2."""
    r = subprocess.run([sys.executable, tool, "--qtree", str(tmp_path / "none")], capture_output=True, text=True)
    assert_refused(r, "is not an executable")
