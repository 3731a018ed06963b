"""Shared by the tests of what people look at: the report page, the viewer, the docs."""
import os
import shutil
import subprocess

import pytest

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("QTREE_BUILD", os.path.join(TOP, "build"))
QTREE = os.path.join(BUILD, "qtree")


def read_png(path):
    """The PNG as an (h, w, 3) float array in 0..1 (matplotlib reads PNG without Pillow)."""
    import matplotlib.image
    image = matplotlib.image.imread(path)
    return image[:, :, :3]


@pytest.fixture(scope="session")
def free_test_run(tmp_path_factory):
    """The main job on scenes/free_test.yaml, once for the session: its output folder."""
    out = tmp_path_factory.mktemp("run") / "free_test"
    r = subprocess.run([QTREE, "run", os.path.join(TOP, "scenes", "free_test.yaml"), "--out", str(out)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    return out


def need(program):
    if shutil.which(program) is None:
        pytest.fail(program + " is not installed: tools/setup installs it")
