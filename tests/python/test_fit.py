"""tools/fit_paper_tables.py on a table with a known answer: a table made of one problem's own
figures is fitted by that problem, at the window that made them, with no error."""
import os
import subprocess
import sys

from conftest import BUILD, TOP

TOOL = os.path.join(TOP, "tools", "fit_paper_tables.py")
PAPER_N5 = os.path.join(TOP, "scenes", "synthetic", "paper_n5.yaml")


def figures(path, window, runs):
    import qtree
    b = qtree.bench(qtree.load_synthetic(path), runs=runs, policies=["lrnd", "hlrnd", "heg"], steady_episodes=window,
                    quiet=True)
    rows = [r.split(",") for r in b.csv().strip().splitlines()[1:]]
    out = {}
    for p in ("lrnd", "hlrnd", "heg"):
        mine = [r for r in rows if r[0] == p]
        firsts = [float(r[4]) for r in mine if float(r[4]) >= 0]
        out[p] = [sum(float(r[2]) for r in mine) / len(mine), sum(float(r[3]) for r in mine) / len(mine),
                  sum(firsts) / len(firsts)]
    return out


def test_a_table_of_known_figures_is_fitted_exactly(tmp_path):
    rows = figures(PAPER_N5, 3, 10)
    table = tmp_path / "table.yaml"
    table.write_text("N: 5\nxi: 10\nlevel: 4\nrows:\n" +
                     "".join("  %s: [%r, %r, %r]\n" % ((p,) + tuple(v)) for p, v in rows.items()))
    out = tmp_path / "fit.yaml"
    r = subprocess.run([sys.executable, TOOL, "--table-file", str(table), "--include", PAPER_N5, "--candidates", "0",
                        "--windows", "3,100", "--betas", "0.001", "--screen-runs", "10", "--runs", "10", "--keep", "2",
                        "--out", str(out)], capture_output=True, text=True, timeout=600,
                       env=dict(os.environ, QTREE_BUILD=BUILD))
    assert r.returncode == 0, r.stderr
    assert "fit: " + PAPER_N5 + ", steady state after 3 episodes" in r.stdout
    assert "mean relative error 0.0 %, worst 0.0 %" in r.stdout
    assert out.read_text().count("access:") == 1


def test_a_bad_table_file_is_refused(tmp_path):
    table = tmp_path / "table.yaml"
    table.write_text("N: 5\nxi: 10\n")
    r = subprocess.run([sys.executable, TOOL, "--table-file", str(table)], capture_output=True, text=True, timeout=60,
                       env=dict(os.environ, QTREE_BUILD=BUILD))
    assert r.returncode == 2
    assert str(table) in r.stderr


def test_the_bundled_fits_reproduce_their_figures():
    """Each scenes/synthetic/*_fit.yaml states its figures (50 seeds) and the options that make
    them; qtree bench gives exactly those, with the paper's figures beside them."""
    import re
    folder = os.path.join(TOP, "scenes", "synthetic")
    fits = sorted(f for f in os.listdir(folder) if f.endswith("_fit.yaml"))
    assert len(fits) >= 2
    for name in fits:
        path = os.path.join(folder, name)
        with open(path) as f:
            text = f.read()
        m = re.search(r"# figures \((\d+) seeds, --steady-episodes (\d+) --beta ([0-9.e-]+)\): (.*)", text)
        assert m, name
        runs, window, beta = int(m.group(1)), int(m.group(2)), float(m.group(3))
        stated = {p.split()[0]: [float(x) for x in p.split()[1:]] for p in m.group(4).split("; ")}
        r = subprocess.run([os.path.join(BUILD, "qtree"), "bench", "--synthetic", path, "--runs", str(runs),
                            "--steady-episodes", str(window), "--beta", str(beta), "--quiet"],
                           capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr
        lines = r.stdout.splitlines()
        for policy, (episodes, calls, first) in stated.items():
            row = next(line for line in lines if line.startswith(policy + " "))
            got = [float(x) for x in re.findall(r"([0-9.]+) \+-", row)]
            assert got == [episodes, calls, first], (name, policy, row)
            paper = lines[lines.index(row) + 1]
            assert paper.strip().startswith("paper"), paper
