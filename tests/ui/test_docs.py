"""Every command the READMEs show is run, and its output compared with what they say it prints.

In a ```console block, `$ ` starts a command (`> ` continues it, as a shell shows a here-document),
the lines after it are its output: stdout, then stderr. A line `...` stands for any number of
lines, `...` inside a line for any text, and a last line `[exit N]` for the exit code (0 when
absent); the command may print more after what is shown. The blocks of one file run in order in
one fresh folder holding links to the repository's scenes, assets, mjcf, src, tests and tools, with
`qtree` and Debian's `python3` (the module importable) first on the PATH. ```sh blocks may only
hold the set-up commands CI itself runs (.ci/run runs tools/test, tools/run is the main job run
above); any other shell command in a README has to be a console block, so that it is run here.
A ```python block is run as a script and must succeed.
"""
import os
import re
import subprocess

import pytest

from conftest import BUILD, TOP

DOCS = ["README.md", "scenes/README.md", "src/README.md", "src/cli/README.md", "src/taskplan/README.md",
        "src/motion/README.md", "src/python/README.md", "tests/README.md", "mjcf/README.md"]
SET_UP = re.compile(r"^(tools/run|tools/test|tools/setup|tools/sanitize|bash \.ci/run|cmake |\(cd build && ctest)")


def blocks(path):
    """(language, first line number, lines) of every fenced block."""
    out, lang, start, body = [], None, 0, []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if lang is None and line.startswith("```"):
                lang, start, body = line[3:].strip(), n, []
            elif lang is not None and line.startswith("```"):
                out.append((lang, start, body))
                lang = None
            elif lang is not None:
                body.append(line)
    return out


def commands(body):
    """(command, expected lines, expected exit code) of a console block."""
    out = []
    for line in body:
        if line.startswith("$ "):
            out.append([line[2:], [], 0])
        elif line.startswith("> ") or line == ">":
            assert out, "a continuation before any command"
            out[-1][0] += "\n" + line[2:]
        else:
            assert out, "output before any command: " + line
            m = re.fullmatch(r"\[exit (\d+)\]", line.strip())
            if m:
                out[-1][2] = int(m.group(1))
            else:
                out[-1][1].append(line)
    return out


def norm(line):
    return " ".join(line.split())


def line_matches(expected, actual):
    parts = [re.escape(norm(p)) for p in expected.split("...")]
    return re.fullmatch(".*".join(parts), norm(actual)) is not None


def matches(expected, actual):
    """Whether the expected lines (with their wildcards) are a prefix-match of the actual ones."""
    def at(i, j):
        if i == len(expected):
            return True
        if norm(expected[i]) == "...":
            return any(at(i + 1, k) for k in range(j, len(actual) + 1))
        return j < len(actual) and line_matches(expected[i], actual[j]) and at(i + 1, j + 1)
    return at(0, 0)


def workspace(tmp_path):
    for name in ("scenes", "assets", "mjcf", "src", "tests", "tools"):
        os.symlink(os.path.join(TOP, name), tmp_path / name)
    bin_dir = tmp_path / ".bin"
    bin_dir.mkdir()
    for program in ("qtree", "qtree-view"):
        if os.path.exists(os.path.join(BUILD, program)):
            os.symlink(os.path.join(BUILD, program), bin_dir / program)
    os.symlink("/usr/bin/python3", bin_dir / "python3")
    env = dict(os.environ)
    env["PATH"] = str(bin_dir) + os.pathsep + env.get("PATH", "")
    env["PYTHONPATH"] = os.path.join(BUILD, "python")
    return env


@pytest.mark.parametrize("doc", DOCS)
def test_every_command_shown_runs_and_prints_what_it_says(doc, tmp_path):
    path = os.path.join(TOP, doc)
    assert os.path.isfile(path), doc + " is missing"
    env = workspace(tmp_path)
    ran = 0
    for lang, start, body in blocks(path):
        if lang in ("sh", "bash", "shell"):
            for line in body:
                text = line.split("#")[0].strip()
                assert not text or SET_UP.match(text), (
                    f"{doc}:{start}: a shell command outside a console block is never run: {line}")
        if lang == "python":
            # a Python block is a script: it must run (from the folder, the module importable)
            r = subprocess.run(["python3", "-"], input="\n".join(body) + "\n", cwd=str(tmp_path), env=env,
                               capture_output=True, text=True, timeout=900)
            assert r.returncode == 0, f"{doc}:{start}: the Python block fails\n{r.stderr[-3000:]}"
            ran += 1
            continue
        if lang != "console":
            continue
        for command, expected, code in commands(body):
            r = subprocess.run(["bash", "-c", command], cwd=str(tmp_path), env=env, capture_output=True, text=True,
                               timeout=900)
            actual = (r.stdout + r.stderr).splitlines()
            where = f"{doc}:{start}: $ {command.splitlines()[0]}"
            assert r.returncode == code, f"{where}: exit {r.returncode}, expected {code}\n{r.stdout}\n{r.stderr[-3000:]}"
            assert matches(expected, actual), (f"{where}: printed\n" + "\n".join(actual[:80]) +
                                               "\n--- where the file says\n" + "\n".join(expected))
            ran += 1
    if doc == "README.md":
        assert ran >= 5


def test_the_matcher_can_fail():
    assert matches(["a ... c", "...", "z"], ["a b c", "x", "y", "z", "tail"])
    assert not matches(["a ... c", "z"], ["a b c", "x", "z"])
    assert not matches(["sequence: A -> B"], ["sequence: B -> A"])


def test_the_top_readme_is_a_first_page():
    with open(os.path.join(TOP, "README.md")) as f:
        lines = f.read().splitlines()
    assert len(lines) <= 160, f"README.md has {len(lines)} lines"
    for doc in DOCS[1:]:
        assert doc in "\n".join(lines) or doc == "src/README.md", doc + " is not linked from README.md"
