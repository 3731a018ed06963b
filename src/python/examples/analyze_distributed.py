"""The exhaustive analysis of a scene on Dask workers: prints exactly the JSON of
`qtree scene analyze SCENE --json --proof physics` (every question asked of the workers' motion
layer; with --no-physics that of `--no-physics`), and the wall time on stderr.

    python3 analyze_distributed.py SCENE [--scheduler ADDRESS] [--workers N] [--no-physics]
                                   [--by-prefix]

The questions go level by level (every feasible prefix of a length in one batch, so that every
worker has work); --by-prefix asks them a prefix at a time, as `qtree scene analyze` does.
"""
import argparse
import sys
import time

from distributed import Client, LocalCluster

import qtree
import qtree.distributed

def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("scene")
    parser.add_argument("--scheduler", help="a Dask scheduler's address (default: a LocalCluster here)")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    parser.add_argument("--no-physics", action="store_true", help="the kinematic layer alone")
    parser.add_argument("--by-prefix", action="store_true", help="a batch per prefix instead of per level")
    a = parser.parse_args()

    client = Client(a.scheduler) if a.scheduler else Client(
        LocalCluster(n_workers=a.workers, threads_per_worker=1, dashboard_address=None))
    scene = qtree.Scene.load(a.scene)
    oracle = qtree.distributed.Oracle(scene, client, no_physics=a.no_physics)
    start = time.monotonic()
    result = qtree.analyze(oracle.problem(), quiet=True, analysis_batches="prefix" if a.by_prefix else "level")
    print(result.to_json())
    print(f"analyze_distributed: {len(client.scheduler_info()['workers'])} workers, {oracle.tasks} tasks, "
          f"{time.monotonic() - start:.1f} s", file=sys.stderr)
    client.close()


if __name__ == "__main__":  # worker processes import this file: only the client runs main
    main()
