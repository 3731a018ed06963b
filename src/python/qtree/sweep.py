"""Sweeps on Dask: problems x policies x seeds, packed into shards, each written when it ends.

    python3 -m qtree.sweep SPEC.yaml [--scheduler ADDRESS] [--out DIR] [--workers N]

SPEC (YAML):

    problems:                         # each a synthetic file, a generated synthetic problem or a scene
      - synthetic: scenes/synthetic/paper_n5.yaml
      - generate: {objects: 20, level: 5, seeds: [1, 3]}    # one problem per seed, inclusive
      - scene: scenes/free_test.yaml
    policies: [lrnd, hlrnd, heg, search]
    seeds: [1, 20]                    # inclusive
    runs_per_shard: 10                # runs of one problem and policy per task
    options: {no_physics: true}       # BenchOptions fields for every run

Without --scheduler a LocalCluster with a worker per core is started (threads_per_worker 1).
DIR gets one JSON file per shard (written atomically when the shard ends; a rerun skips the
shards whose file is there for the same spec and build), then per problem the table `qtree
bench` prints (<problem>.txt) and every run (<problem>.csv). A shard that fails (a bad scene)
is written as <shard>.error.json with the error; the others go on. Every result records the
qtree commit, the MuJoCo version and the options, and a result of another build is never merged.
"""

import argparse
import hashlib
import json
import os
import socket
import sys
import tempfile
import time

import yaml

import qtree
from qtree import _qtree


class SpecError(ValueError):
    """A sweep spec that cannot be run (the file and what was expected)."""


def load_spec(path):
    with open(path) as f:
        try:
            spec = yaml.safe_load(f)
        except yaml.YAMLError as e:
            raise SpecError(f"{path}: YAML syntax error: {e}") from None
    if not isinstance(spec, dict):
        raise SpecError(f"{path}: expected a map with problems, policies and seeds")
    unknown = set(spec) - {"problems", "policies", "seeds", "runs_per_shard", "options"}
    if unknown:
        raise SpecError(f"{path}: unknown keys {sorted(unknown)} (expected problems, policies, seeds, runs_per_shard, options)")
    for key in ("problems", "policies", "seeds"):
        if key not in spec:
            raise SpecError(f"{path}: expected '{key}'")
    seeds = spec["seeds"]
    if not (isinstance(seeds, list) and len(seeds) == 2 and all(isinstance(s, int) for s in seeds) and 1 <= seeds[0] <= seeds[1]):
        raise SpecError(f"{path}: seeds: expected [first, last], 1 <= first <= last")
    options = spec.get("options") or {}
    for key in options:
        if key not in qtree.BenchOptions.fields or key in ("runs", "first_seed", "policies", "csv", "plot", "policy", "seed"):
            raise SpecError(f"{path}: options: '{key}' is not a run option (expected BenchOptions fields)")
    base = os.path.dirname(os.path.abspath(path))
    problems = []
    for p in spec["problems"]:
        if not isinstance(p, dict) or len(p) != 1:
            raise SpecError(f"{path}: a problem: expected one of synthetic: FILE, scene: FILE, generate: {{...}}")
        (kind, value), = p.items()
        if kind in ("synthetic", "scene"):
            problems.append({"kind": kind, "path": value if os.path.isabs(value) else os.path.join(base, value),
                             "name": os.path.splitext(os.path.basename(value))[0]})
        elif kind == "generate":
            lo, hi = value.get("seeds", [1, 1])
            for s in range(lo, hi + 1):
                problems.append({"kind": "generate", "objects": value["objects"], "level": value["level"], "seed": s,
                                 "name": f"gen_n{value['objects']}_l{value['level']}_s{s}"})
        else:
            raise SpecError(f"{path}: a problem: unknown kind '{kind}'")
    return {"problems": problems, "policies": list(spec["policies"]), "seeds": seeds,
            "runs_per_shard": int(spec.get("runs_per_shard", 10)), "options": options}


def shards(spec):
    """Every shard: one problem, one policy, a range of seeds."""
    out = []
    first, last = spec["seeds"]
    for problem in spec["problems"]:
        for policy in spec["policies"]:
            for start in range(first, last + 1, spec["runs_per_shard"]):
                runs = min(spec["runs_per_shard"], last - start + 1)
                out.append({"problem": problem, "policy": policy, "first_seed": start, "runs": runs,
                            "options": spec["options"]})
    return out


def shard_id(shard):
    text = json.dumps(shard, sort_keys=True)
    return f"{shard['problem']['name']}-{shard['policy']}-{shard['first_seed']:06d}-" + hashlib.sha1(text.encode()).hexdigest()[:10]


def _problem(p):
    if p["kind"] == "synthetic":
        return qtree.load_synthetic(p["path"])
    if p["kind"] == "scene":
        return qtree.Problem.of_scene(qtree.Scene.load(p["path"])._native)
    fd, path = tempfile.mkstemp(suffix=".yaml")
    os.close(fd)
    try:
        with open(path, "w") as f:
            f.write(_qtree.generate_synthetic(p["objects"], p["level"], p["seed"]))
        return qtree.load_synthetic(path)
    finally:
        os.remove(path)


def run_shard(shard):
    """On a worker: the shard's runs, as qtree bench's CSV, with what they were made with."""
    options = dict(shard["options"])
    options.update(runs=shard["runs"], first_seed=shard["first_seed"], policies=[shard["policy"]], quiet=True,
                   threads=1)
    start = time.perf_counter()
    result = qtree.bench(_problem(shard["problem"]), **options)
    return {"shard": shard, "csv": result.csv(), "build": qtree.build_info(),
            "seconds": round(time.perf_counter() - start, 3), "worker": f"{socket.gethostname()}:{os.getpid()}"}


def _write(path, data):
    tmp = f"{path}.tmp.{os.getpid()}"
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1)
    os.replace(tmp, path)


def _done(out, shard):
    """The shard's result when DIR holds it for this spec and build."""
    path = os.path.join(out, shard_id(shard) + ".json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        try:
            data = json.load(f)
        except json.JSONDecodeError:
            return None
    return data if data.get("shard") == shard and data.get("build") == qtree.build_info() else None


def run(spec, client, out, progress=sys.stderr):
    """Runs the shards not in `out` yet on `client`; returns {problem: (table, csv)} and the failures."""
    os.makedirs(out, exist_ok=True)
    from distributed import as_completed
    todo, results = [], {}
    for shard in shards(spec):
        done = _done(out, shard)
        if done is None:
            todo.append(shard)
        else:
            results[shard_id(shard)] = done
    print(f"sweep: {len(results)} shards done before, {len(todo)} to run", file=progress)
    failures = []
    total = len(results) + len(todo)
    start, busy, workers = time.perf_counter(), 0.0, set()
    futures = {client.submit(run_shard, s, pure=False, key="qtree-shard-" + shard_id(s)): s for s in todo}
    for future in as_completed(futures):
        shard = futures[future]
        sid = shard_id(shard)
        try:
            data = future.result()
        except Exception as e:  # noqa: BLE001 - a failed shard is reported, the rest go on
            failures.append((sid, f"{type(e).__name__}: {e}"))
            _write(os.path.join(out, sid + ".error.json"), {"shard": shard, "error": f"{type(e).__name__}: {e}"})
            print(f"sweep: shard {sid} failed: {e}", file=progress)
            continue
        _write(os.path.join(out, sid + ".json"), data)
        results[sid] = data
        busy += data["seconds"]
        workers.add(data["worker"])
        print(f"sweep: shard {sid} done ({len(results)} of {total})", file=progress, flush=True)
    if todo:
        print(f"sweep: {len(todo)} shards in {time.perf_counter() - start:.1f} s on {len(workers)} workers, "
              f"{busy:.1f} s of runs", file=progress)
    tables = {}
    order = {p: i for i, p in enumerate(["rnd", "lrnd", "hlrnd", "heg", "bheg", "search"])}
    for problem in spec["problems"]:
        rows, header = [], None
        for data in results.values():
            if data["shard"]["problem"] != problem:
                continue
            lines = data["csv"].splitlines()
            header = lines[0]
            rows += lines[1:]
        if header is None:
            continue
        rows.sort(key=lambda r: (order.get(r.split(",")[0], 99), int(r.split(",")[1])))
        csv = "\n".join([header] + rows) + "\n"
        published = {}
        if problem.get("kind") == "synthetic":
            published = qtree.load_synthetic(problem["path"]).published
        table = _qtree.bench_table(csv, published)
        tables[problem["name"]] = (table, csv)
        with open(os.path.join(out, problem["name"] + ".csv"), "w") as f:
            f.write(csv)
        with open(os.path.join(out, problem["name"] + ".txt"), "w") as f:
            f.write(table)
    return tables, failures


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m qtree.sweep", description=__doc__.split("\n")[0])
    parser.add_argument("spec")
    parser.add_argument("--scheduler", help="a Dask scheduler's address (default: a LocalCluster here)")
    parser.add_argument("--out", default="sweep", help="folder of the shards and the tables (default ./sweep)")
    parser.add_argument("--workers", type=int, default=os.cpu_count(), help="LocalCluster workers (default: cores)")
    a = parser.parse_args(argv)
    try:
        spec = load_spec(a.spec)
    except (SpecError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    from distributed import Client, LocalCluster
    if a.scheduler:
        client = Client(a.scheduler)
    else:
        client = Client(LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None))
    try:
        tables, failures = run(spec, client, a.out)
    except KeyboardInterrupt:
        print(f"sweep: interrupted; the shards finished so far are in {a.out}, a rerun resumes", file=sys.stderr)
        return 130
    finally:
        client.close()
    for name, (table, _) in tables.items():
        print(f"{name}\n{table}")
    for sid, error in failures:
        print(f"failed: {sid}: {error}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
