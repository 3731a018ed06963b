"""Tests for qtree on Dask: the distributed oracle against the in-process one, sweeps on a
LocalCluster and on a loopback deployment with a worker killed, resumed sweeps, a bad scene."""
import json
import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest
from distributed import Client, LocalCluster

import qtree
import qtree.distributed
import qtree.sweep
from conftest import BUILD, TOP

QTREE = os.path.join(BUILD, "qtree")
FREE = os.path.join(TOP, "scenes", "free_test.yaml")
PAPER_N5 = os.path.join(TOP, "scenes", "synthetic", "paper_n5.yaml")


@pytest.fixture(scope="module")
def client():
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_the_distributed_analysis_is_the_cli_json(client, tmp_path):
    scene = qtree.Scene.load(FREE)
    oracle = qtree.distributed.Oracle(scene, client)
    mine = qtree.analyze(oracle.problem(), quiet=True)
    # physics asked every question, as the CLI's --proof physics does (its default asks the
    # kinematic layer first)
    theirs = subprocess.run([QTREE, "scene", "analyze", FREE, "--json", "--proof", "physics"], capture_output=True,
                            text=True)
    assert theirs.returncode == 0, theirs.stderr
    assert mine.to_json() + "\n" == theirs.stdout
    assert mine.proof == "physics"
    assert oracle.tasks > 0
    # its answers go into a cache the CLI reads: the same plan, no motion-layer call
    cache = tmp_path / "cache.json"
    oracle.save_cache(cache)
    out = subprocess.run([QTREE, "plan", FREE, "--proof", "physics", "--cache", str(cache), "--json", "--quiet"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["sequence"] == ["B", "target"]
    # with the workers' motion records, the same the in-process oracle keeps for the plan's moves
    own = tmp_path / "own.json"
    out = subprocess.run([QTREE, "plan", FREE, "--proof", "physics", "--cache", str(own), "--json", "--quiet"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr

    def records(path):
        with open(path) as f:
            return {json.dumps(r["sequence"]): r for r in json.load(f)["extra"]["records"]}
    mine, theirs = records(cache), records(own)
    assert set(mine) >= {'["B"]', '["B", "target"]'}
    for key in ('["B"]', '["B", "target"]'):
        assert mine[key] == theirs[key]


def test_a_plan_on_the_distributed_kinematic_oracle_is_the_in_process_plan(client):
    scene = qtree.Scene.load(FREE)
    oracle = qtree.distributed.Oracle(scene, client, no_physics=True)
    mine = json.loads(qtree.plan(oracle.problem(), policy="search", quiet=True).to_json())
    theirs = json.loads(qtree.plan(scene, policy="search", no_physics=True, quiet=True).to_json())
    for j in (mine, theirs):
        j.pop("timing"), j.pop("source"), j.pop("steps", None), j.pop("scene", None)
    assert mine == theirs


SPEC = """
problems:
  - synthetic: {paper}
  - generate: {{objects: 12, level: 4, seeds: [1, 2]}}
policies: [lrnd, heg, search]
seeds: [1, 6]
runs_per_shard: 3
"""


def spec_file(tmp_path):
    path = tmp_path / "spec.yaml"
    path.write_text(SPEC.format(paper=PAPER_N5))
    return str(path)


def test_a_sweep_gives_qtree_bench_tables_and_resumes(client, tmp_path):
    spec = qtree.sweep.load_spec(spec_file(tmp_path))
    out = str(tmp_path / "out")
    tables, failures = qtree.sweep.run(spec, client, out, progress=open(os.devnull, "w"))
    assert not failures
    bench = subprocess.run([QTREE, "bench", "--synthetic", PAPER_N5, "--runs", "6", "--policies", "lrnd", "heg", "search"],
                           capture_output=True, text=True)
    assert tables["paper_n5"][0] == bench.stdout
    assert len(tables) == 3 and all(t[1].count("\n") == 1 + 3 * 6 for t in tables.values())
    # a rerun computes no finished shard; a removed one is computed again, the same (but for
    # how long it took and where)
    shard = sorted(f for f in os.listdir(out) if f.startswith("paper_n5-heg"))[0]

    def result(path):
        data = json.load(open(path))
        assert data.pop("seconds") >= 0 and ":" in data.pop("worker")
        return data
    before = result(os.path.join(out, shard))
    os.remove(os.path.join(out, shard))
    log = tmp_path / "log"
    with open(log, "w") as progress:
        again, _ = qtree.sweep.run(spec, client, out, progress=progress)
    assert "17 shards done before, 1 to run" in log.read_text()
    assert result(os.path.join(out, shard)) == before
    assert again == tables


def test_a_bad_scene_fails_only_its_shards(client, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\ntable: {size: [1, 1], height: 0.7}\n")
    path = tmp_path / "spec2.yaml"
    path.write_text(SPEC.format(paper=PAPER_N5).replace("problems:\n", f"problems:\n  - scene: {bad}\n", 1))
    spec = qtree.sweep.load_spec(str(path))
    tables, failures = qtree.sweep.run(spec, client, str(tmp_path / "out"), progress=open(os.devnull, "w"))
    assert failures and all(sid.startswith("bad-") for sid, _ in failures)
    assert all("SceneError" in error and str(bad) in error for _, error in failures)
    assert set(tables) == {"paper_n5", "gen_n12_l4_s1", "gen_n12_l4_s2"}
    assert os.path.exists(tmp_path / "out" / (failures[0][0] + ".error.json"))


def test_a_worker_killed_mid_sweep_loses_nothing(tmp_path):
    """A loopback deployment: dask-scheduler and two dask-worker processes on 127.0.0.1."""
    env = dict(os.environ)
    sched_file = tmp_path / "scheduler.json"
    procs = [subprocess.Popen(["dask-scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                               "--scheduler-file", str(sched_file)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)]
    try:
        for _ in range(200):
            if sched_file.exists() and sched_file.stat().st_size > 0:
                break
            time.sleep(0.1)
        for _ in range(2):
            procs.append(subprocess.Popen(["dask-worker", "--scheduler-file", str(sched_file), "--nthreads", "1",
                                           "--no-dashboard", "--host", "127.0.0.1"], env=env,
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        c = Client(scheduler_file=str(sched_file))
        c.wait_for_workers(2, timeout=60)
        spec_text = SPEC.format(paper=PAPER_N5).replace("seeds: [1, 6]", "seeds: [1, 12]").replace(
            "runs_per_shard: 3", "runs_per_shard: 2")
        (tmp_path / "spec.yaml").write_text(spec_text)
        spec = qtree.sweep.load_spec(str(tmp_path / "spec.yaml"))
        log = tmp_path / "log"
        killed = []

        class Killer:
            """Kills a worker after the first shard finished."""

            def write(self, text):
                with open(log, "a") as f:
                    f.write(text)
                if "done (" in text and not killed:
                    procs[1].send_signal(signal.SIGKILL)
                    killed.append(1)

            def flush(self):
                pass

        tables, failures = qtree.sweep.run(spec, c, str(tmp_path / "out"), progress=Killer())
        c.close()
        assert killed and not failures
        reference, _ = qtree.sweep.run(spec, Client(LocalCluster(n_workers=1, threads_per_worker=1,
                                                                  dashboard_address=None)),
                                       str(tmp_path / "reference"), progress=open(os.devnull, "w"))
        assert tables == reference  # identical results, nothing lost, nothing counted twice
        shards = [f for f in os.listdir(tmp_path / "out") if f.endswith(".json") and "error" not in f]
        assert len(shards) == len(qtree.sweep.shards(spec))
    finally:
        for p in procs:
            p.kill()


def test_the_distributed_analysis_example_prints_the_cli_json():
    script = os.path.join(TOP, "src", "python", "examples", "analyze_distributed.py")
    out = subprocess.run([sys.executable, script, FREE, "--no-physics"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    theirs = subprocess.run([QTREE, "scene", "analyze", FREE, "--no-physics", "--json"], capture_output=True, text=True)
    assert out.stdout == theirs.stdout


def test_the_paper_sweep_example_runs_on_a_small_scale(client, tmp_path):
    spec = qtree.sweep.load_spec(os.path.join(TOP, "src", "python", "examples", "sweep_paper.yaml"))
    assert len(spec["problems"]) == 23 and len(spec["policies"]) == 6
    assert all(os.path.exists(p["path"]) for p in spec["problems"] if p["kind"] == "synthetic")
    assert len(qtree.sweep.shards(spec)) == 23 * 6 * 2
    # its three paper problems and two of its generated ones, every policy, 2 seeds
    spec["problems"], spec["seeds"] = spec["problems"][:5], [1, 2]
    tables, failures = qtree.sweep.run(spec, client, str(tmp_path / "out"), progress=open(os.devnull, "w"))
    assert not failures
    assert sorted(tables) == sorted(["paper_n5", "paper_n10", "paper_n15", "gen_n20_l6_s1", "gen_n20_l6_s2"])
    assert all(t[1].count("\n") == 1 + 6 * 2 for t in tables.values())
    bench = subprocess.run([QTREE, "bench", "--synthetic", spec["problems"][1]["path"], "--runs", "2", "--policies",
                            "rnd", "lrnd", "hlrnd", "heg", "bheg", "search"], capture_output=True, text=True)
    assert tables["paper_n10"][0] == bench.stdout


def test_a_user_arm_is_analysed_on_the_workers_as_the_cli_analyses_it(client):
    # the scene's text goes with its folder: the workers read the arm's description and MJCF there
    user = os.path.join(TOP, "tests", "arms", "ur5e", "ur5e_table.yaml")
    oracle = qtree.distributed.Oracle(qtree.Scene.load(user), client)
    mine = qtree.analyze(oracle.problem(), quiet=True)
    theirs = subprocess.run([QTREE, "scene", "analyze", user, "--json", "--proof", "physics"], capture_output=True,
                            text=True)
    assert theirs.returncode == 0, theirs.stderr
    assert mine.to_json() + "\n" == theirs.stdout
    assert oracle.tasks > 0
    assert json.loads(mine.to_json())["feasible_sequences"] == 2
