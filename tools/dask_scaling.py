#!/usr/bin/python3
"""How the distributed oracle would scale, from measurements on this machine: the widths of the
batches the exhaustive analysis and the blocker-guided proof ask, Dask's per-task overhead on a
loopback deployment, and the speedup those predict for more workers.

It runs the analysis of SCENE (a batch per prefix, then a batch per level) and its proof through
`qtree.distributed.Oracle` on LocalClusters (worker processes on 127.0.0.1, one thread each) of
1 and of 2 workers, records every batch
(questions, tasks, seconds), times no-op tasks on the same cluster (one at a time: the round
trip; 400 at once: the cost per task), and predicts for W workers, batch by batch:

    T_W = sum over batches of  L + ceil(b / W) * c + (W > 1) * R

b the batch's questions, c its seconds per question on 1 worker (its time less the round trip
L, over b), R the seconds per batch that a worker without the prefix's state spends replaying
it, fitted to the 2-worker run. The speedup is T_1 / T_W.

Usage: dask_scaling.py SCENE [--physics] [--predict 2,8,32] [--tasks 400] [--json]
                       [--build build]
Progress on stderr; the report (or --json) on stdout. Exit codes: 0 done, 2 bad input.
"""
import argparse
import json
import math
import os
import sys
import time

from tool_args import fail, numbers

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BINS = [(1, 1), (2, 3), (4, 7), (8, 15), (16, 31), (32, 63), (64, 10**9)]


def histogram(batches):
    counts = []
    for lo, hi in BINS:
        counts.append(sum(1 for b, _, _ in batches if lo <= b <= hi))
    return counts


def overhead(client, tasks):
    """Seconds: a no-op task's round trip (submitted and gathered alone), and per task of `tasks`
    submitted at once."""
    client.submit(abs, -1, pure=False).result()  # warm the connections
    start = time.monotonic()
    for i in range(20):
        client.submit(abs, -i, pure=False).result()
    latency = (time.monotonic() - start) / 20
    start = time.monotonic()
    client.gather([client.submit(abs, -i, pure=False) for i in range(tasks)])
    return latency, (time.monotonic() - start) / tasks


JOBS = ("analysis_by_prefix", "analysis_by_level", "proof")


def measure(qtree, scene, workers, physics, policy):
    """The analysis (a batch per prefix, then per level) and the proof through the distributed
    oracle on `workers` worker processes, each on a fresh cluster (a worker keeps the answers it
    computed): their batches, wall times and results."""
    from distributed import Client, LocalCluster
    import qtree.distributed
    out = {"workers": workers}
    for job in JOBS:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
        try:
            oracle = qtree.distributed.Oracle(scene, client, no_physics=not physics)
            start = time.monotonic()
            if job == "proof":
                result = json.loads(qtree.plan(oracle.problem(), policy=policy, quiet=True).to_json())
            else:
                batches = "prefix" if job == "analysis_by_prefix" else "level"
                result = json.loads(qtree.analyze(oracle.problem(), quiet=True, analysis_batches=batches).to_json())
            out[job] = {"seconds": time.monotonic() - start, "batches": oracle.batches,
                        "oracle_calls": result.get("oracle_calls")}
            print(f"dask_scaling: {workers} worker(s), {job}: {len(oracle.batches)} batches, "
                  f"{out[job]['seconds']:.1f} s", file=sys.stderr)
            if workers == 1 and "latency" not in out:
                out["latency"], out["per_task"] = overhead(client, TASKS[0])
        finally:
            client.close()
            cluster.close()
    return out


TASKS = [400]


def predict(one, two, latency, ws):
    """Predicted seconds and speedups for each worker count in `ws`, from the 1-worker batches
    and the 2-worker run's time (which fits R)."""
    batches = one["batches"]
    cost = [max(0.0, s - latency) / b for b, _, s in batches]

    def model(w, replay):
        return sum(latency + math.ceil(b / w) * c + (replay if w > 1 else 0.0)
                   for (b, _, _), c in zip(batches, cost))

    replay = max(0.0, (two["seconds"] - model(2, 0.0)) / max(1, len(batches)))
    t1 = model(1, 0.0)
    return replay, [{"workers": w, "seconds": model(w, replay), "speedup": t1 / model(w, replay),
                     "ideal": t1 / model(w, 0.0)} for w in ws]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene")
    ap.add_argument("--physics", action="store_true", help="the physics oracle (default: the kinematic layer)")
    ap.add_argument("--policy", default="search", help="the proof's policy (default: search)")
    ap.add_argument("--predict", default="2,8,32", help="worker counts to predict (default 2,8,32)")
    ap.add_argument("--tasks", type=int, default=400, help="no-op tasks timed at once (default 400)")
    ap.add_argument("--build", default=os.path.join(TOP, "build"), help="the build tree (its python/ holds qtree)")
    ap.add_argument("--json", action="store_true", help="print the measurements and predictions as JSON")
    a = ap.parse_args()
    ws = numbers(a.predict, "predict", positive=True)
    if a.tasks < 1:
        fail(f"--tasks: expected a positive integer, got {a.tasks}")
    TASKS[0] = a.tasks
    if not os.path.isfile(a.scene):
        fail(f"{a.scene}: no such scene file")
    module = os.path.join(a.build, "python")
    if not os.path.isdir(os.path.join(module, "qtree")):
        fail(f"{module}: no qtree module there (build first, or give --build)")
    sys.path.insert(0, module)
    os.environ["PYTHONPATH"] = module + os.pathsep + os.environ.get("PYTHONPATH", "")
    import qtree
    try:
        scene = qtree.Scene.load(a.scene)
    except qtree.SceneError as e:  # the scene's own sentence: file, line, what was expected
        fail(str(e))

    one = measure(qtree, scene, 1, a.physics, a.policy)
    two = measure(qtree, scene, 2, a.physics, a.policy)
    report = {"scene": a.scene, "oracle": "physics" if a.physics else "kinematic",
              "latency_s": one["latency"], "per_task_s": one["per_task"], "bins": [list(b) for b in BINS], "jobs": {}}
    for job in JOBS:
        replay, rows = predict(one[job], two[job], one["latency"], ws)
        b1 = one[job]["batches"]
        report["jobs"][job] = {
            "oracle_calls": one[job]["oracle_calls"], "batches": len(b1),
            "questions": sum(b for b, _, _ in b1), "histogram": histogram(b1),
            "seconds_1": one[job]["seconds"], "seconds_2": two[job]["seconds"],
            "measured_speedup_2": one[job]["seconds"] / two[job]["seconds"],
            "replay_s_per_batch": replay, "predicted": rows}
    if a.json:
        print(json.dumps(report, indent=2))
        return
    print(f"{a.scene}, {report['oracle']} layer; Dask on loopback: a task's round trip "
          f"{1000 * report['latency_s']:.1f} ms, {1000 * report['per_task_s']:.2f} ms per task of {a.tasks} at once")
    labels = [f"{lo}" if lo == hi else (f"{lo}-{hi}" if hi < 10**9 else f"{lo}+") for lo, hi in BINS]
    for job, r in report["jobs"].items():
        print(f"\n{job}: {r['batches']} batches, {r['questions']} questions ({r['oracle_calls']} oracle calls); "
              f"1 worker {r['seconds_1']:.1f} s, 2 workers {r['seconds_2']:.1f} s "
              f"({r['measured_speedup_2']:.2f}x); replay {r['replay_s_per_batch']:.3f} s per batch")
        print("  batch width  " + "".join(f"{x:>7}" for x in labels))
        print("  batches      " + "".join(f"{x:>7}" for x in r["histogram"]))
        for p in r["predicted"]:
            print(f"  {p['workers']:>3} workers: {p['seconds']:8.1f} s predicted, {p['speedup']:.2f}x "
                  f"(without replays {p['ideal']:.2f}x)")


if __name__ == "__main__":  # worker processes import this file: only the client runs main
    main()
