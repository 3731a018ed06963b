#!/usr/bin/python3
"""The planner at scale: generates tables of N obstacles whose unique optimum is at a given level
(`qtree scene generate --obstacles N --level L --seed S`, checked on the kinematic layer), then
plans each with the blocker-guided search, on the kinematic layer and (with --physics) with the
lazy proof, and prints per table and per size the oracle calls, wall time and peak memory of
the plan ("found": a sequence; "proven": its level, or that none exists, certified;
"violations": the monotonicity violations among the answers the search met, from its
certificate; with --analyze, also every sequence analysed and all the table's violations). With --csv and --plot, writes the rows and a plot of calls, seconds and MB by size.

Usage: bench_scale.py [--sizes 15,25,40,60] [--seeds 1,2,3] [--level 6] [--physics] [--analyze] [--time-limit 300]
                      [--qtree build/qtree] [--dir DIR] [--csv FILE] [--plot FILE.png]
Progress on stderr, the table on stdout. Exit codes: 0 done, 2 bad input.
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import time

from tool_args import fail, numbers


def run_child(command):
    """Like timed(), measuring the child's peak memory with wait4."""
    start = time.monotonic()
    p = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    out = p.stdout.read()
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    return p.returncode, out, time.monotonic() - start, usage.ru_maxrss / 1024.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="15,25,40,60")
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--level", type=int, default=6)
    ap.add_argument("--physics", action="store_true", help="also plan with physics (the lazy proof)")
    ap.add_argument("--analyze", action="store_true",
                    help="also analyse every sequence on the kinematic layer (qtree scene analyze --kinematic): "
                         "the table's feasible sequences and all its monotonicity violations")
    ap.add_argument("--qtree", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "qtree"))
    ap.add_argument("--dir", default="scale_tables", help="where the generated tables are written (reused)")
    ap.add_argument("--max-draws", type=int, default=10)
    ap.add_argument("--time-limit", type=float, default=300.0, help="seconds a plan may take (qtree plan --time-limit)")
    ap.add_argument("--csv")
    ap.add_argument("--plot")
    a = ap.parse_args()
    sizes, seeds = numbers(a.sizes, "sizes"), numbers(a.seeds, "seeds")
    if not os.access(a.qtree, os.X_OK):
        fail(f"--qtree: {a.qtree} is not an executable")
    if not a.time_limit > 0:
        fail(f"--time-limit: expected a positive number of seconds, got {a.time_limit}")
    os.makedirs(a.dir, exist_ok=True)
    modes = ["kinematic"] + (["physics"] if a.physics else []) + (["analysis"] if a.analyze else [])
    rows = []
    for n in sizes:
        for seed in seeds:
            table = os.path.join(a.dir, f"gen_n{n}_l{a.level}_s{seed}.yaml")
            if not os.path.exists(table):
                print(f"bench_scale: generating {table}", file=sys.stderr)
                code, _, wall, _ = run_child([a.qtree, "scene", "generate", "--obstacles", str(n), "--level",
                                              str(a.level), "--seed", str(seed), "--max-draws", str(a.max_draws),
                                              "-o", table])
                if code != 0:
                    print(f"bench_scale: no table of {n} at level {a.level} for seed {seed} ({wall:.1f} s)", file=sys.stderr)
                    continue
            for mode in modes:
                if mode == "analysis":
                    command = [a.qtree, "scene", "analyze", table, "--kinematic", "--json", "--quiet",
                               "--time-limit", str(a.time_limit)]
                else:
                    command = [a.qtree, "plan", table, "--json", "--quiet", "--time-limit", str(a.time_limit)] + (
                        ["--kinematic"] if mode == "kinematic" else [])
                code, out, wall, mb = run_child(command)
                try:
                    j = json.loads(out)
                except json.JSONDecodeError:
                    j = {}
                if mode == "analysis":
                    row = {"obstacles": n, "seed": seed, "mode": mode, "exit": code,
                           "level": j.get("optimal_level", 0) if j.get("solvable") else 0,
                           "proven": bool(j) and not j.get("truncated", True), "method": "exhaustive" if j else "",
                           "calls": j.get("oracle_calls", 0), "physics_calls": "",
                           "monotonicity": j.get("monotonicity_violations", 0),
                           "seconds": round(wall, 2), "peak_mb": round(mb, 1)}
                else:
                    row = {"obstacles": n, "seed": seed, "mode": mode, "exit": code,
                           "level": len(j.get("sequence", [])), "proven": bool(j.get("certificate", {}).get("proven")),
                           "method": j.get("certificate", {}).get("method", ""),
                           "calls": j.get("oracle_calls", 0), "physics_calls": j.get("physics_calls", ""),
                           "monotonicity": sum(v.startswith("monotonicity") for v in
                                               j.get("certificate", {}).get("violations", [])),
                           "seconds": round(wall, 2), "peak_mb": round(mb, 1)}
                rows.append(row)
                print(f"bench_scale: n={n} seed={seed} {mode}: level {row['level']}, {row['calls']} calls, "
                      f"{wall:.1f} s, {mb:.0f} MB, {row['method'] or ('stopped by the time limit' if code == 3 else 'unproven')}, "
                      f"{row['monotonicity']} monotonicity violations {'in all' if mode == 'analysis' else 'met'}",
                      file=sys.stderr)
    print(f"{'obstacles':>9} {'mode':>9} {'tables':>6} {'found':>5} {'proven':>6} {'calls':>12} {'seconds':>14} {'peak MB':>14} "
          f"{'violations':>10}")
    for n in sizes:
        for mode in modes:
            rs = [r for r in rows if r["obstacles"] == n and r["mode"] == mode]
            if not rs:
                continue
            def span(key):
                v = [r[key] for r in rs]
                return f"{statistics.mean(v):.1f} ({min(v):g}-{max(v):g})"
            print(f"{n:>9} {mode:>9} {len(rs):>6} {sum(r['level'] > 0 for r in rs):>5} {sum(r['proven'] for r in rs):>6} {span('calls'):>12} "
                  f"{span('seconds'):>14} {span('peak_mb'):>14} {sum(r['monotonicity'] for r in rs):>10}")
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["obstacles"])
            w.writeheader()
            w.writerows(rows)
    if a.plot and rows:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
        for ax, key, label in zip(axes, ["calls", "seconds", "peak_mb"], ["oracle calls", "wall s", "peak MB"]):
            for mode in modes:
                xs = [n for n in sizes if any(r["obstacles"] == n and r["mode"] == mode for r in rows)]
                ys = [statistics.mean(r[key] for r in rows if r["obstacles"] == n and r["mode"] == mode) for n in xs]
                ax.plot(xs, ys, marker="o", label=mode)
            ax.set_xlabel("obstacles")
            ax.set_title(label)
            ax.grid(alpha=0.3)
        axes[0].legend()
        fig.suptitle(f"blocker-guided search on generated tables, level {a.level}, seeds {a.seeds}")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
