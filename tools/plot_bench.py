#!/usr/bin/env python3
"""Draws the CSV that `qtree bench --csv` writes as the paper's Fig. 4 and 5 and the planners'
comparison: per policy, the mean and standard deviation over seeds of the first episode whose
sequence is optimal (1st*), the episodes to the steady state (rounds of questions for the
blocker-guided search) and the motion-planner calls, with the share of seeds whose sequence
was optimal.

Usage: plot_bench.py BENCH.csv OUT.png [--title TEXT]
Exit codes: 0 written, 2 bad input (a message names the file and line).
"""
import argparse
import csv
import math
import os
import sys


def fail(message):
    print(f"error: {message}", file=sys.stderr)
    sys.exit(2)


def read_runs(path):
    """The runs by policy, in the order the policies first appear."""
    needed = ["policy", "seed", "episodes", "oracle_calls", "first_optimal_episode", "optimal"]
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            missing = [k for k in needed if k not in (reader.fieldnames or [])]
            if missing:
                fail(f"{path}:1: expected the columns {', '.join(needed)} (missing {', '.join(missing)})")
            runs = {}
            for line, row in enumerate(reader, start=2):
                try:
                    values = {k: float(row[k]) for k in needed[2:]}
                except (TypeError, ValueError):
                    fail(f"{path}:{line}: expected numbers in {', '.join(needed[2:])}")
                if not all(math.isfinite(v) for v in values.values()):
                    fail(f"{path}:{line}: expected finite numbers")
                runs.setdefault(row["policy"], []).append(values)
    except OSError as e:
        fail(f"{path}: cannot read: {e.strerror}")
    if not runs:
        fail(f"{path}: no runs")
    return runs


def mean_std(values):
    if not values:
        return math.nan, 0.0
    m = sum(values) / len(values)
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / len(values))


PAPER = ["rnd", "lrnd", "hlrnd", "heg"]
LABELS = {"rnd": "RND", "lrnd": "LRND", "hlrnd": "H-LRND", "heg": "H-\u03b5-greedy",
          "bheg": "blocker-informed H-\u03b5-greedy", "search": "blocker-guided search"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("csv")
    parser.add_argument("out")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    runs = read_runs(args.csv)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        fail("matplotlib is not installed (tools/setup installs python3-matplotlib)")

    policies = list(runs)
    panels = [
        ("first_optimal_episode", "1st*: first optimal episode (Fig. 4)", "episode"),
        ("episodes", "episodes to the steady state (Fig. 5)", "episodes (search: rounds)"),
        ("oracle_calls", "motion-planner calls", "oracle calls"),
    ]
    colours = {p: ("#4c72b0" if p in PAPER else "#dd8452") for p in policies}
    fig, axes = plt.subplots(1, 3, figsize=(13, 5.2), dpi=110)
    for ax, (key, title, unit) in zip(axes, panels):
        means, stds = [], []
        for p in policies:
            # a run that never reached the optimum has no 1st* (-1 in the CSV)
            values = [r[key] for r in runs[p] if not (key == "first_optimal_episode" and r[key] < 0)]
            m, s = mean_std(values)
            means.append(m)
            stds.append(s)
        x = range(len(policies))
        heights = [0.0 if math.isnan(m) else m for m in means]
        bars = ax.bar(x, heights, yerr=stds, capsize=4, color=[colours[p] for p in policies],
                      edgecolor="black", linewidth=0.6)
        for bar, m in zip(bars, means):
            text = "n/a" if math.isnan(m) else f"{m:.0f}"
            ax.annotate(text, (bar.get_x() + bar.get_width() / 2, bar.get_height()),
                        xytext=(0, 3), textcoords="offset points", ha="center", va="bottom", fontsize=8)
        ax.set_xticks(list(x))
        ax.set_xticklabels([LABELS.get(p, p) for p in policies], fontsize=8, rotation=30, ha="right")
        ax.set_title(title, fontsize=10)
        ax.set_ylabel(unit)
        ax.set_ylim(bottom=0)
        ax.grid(axis="y", alpha=0.3)
    shares = ", ".join(
        f"{LABELS.get(p, p)} {100 * sum(r['optimal'] for r in runs[p]) / len(runs[p]):.0f} %"
        for p in policies)
    seeds = max(len(v) for v in runs.values())
    from matplotlib.patches import Patch
    fig.legend(handles=[Patch(color="#4c72b0", label="the paper's policies"),
                        Patch(color="#dd8452", label="blocker-based planners")],
               loc="upper right", fontsize=8)
    fig.suptitle((args.title + ": " if args.title else "") + f"mean and standard deviation over {seeds} seeds",
                 fontsize=11)
    fig.text(0.5, 0.01, "optimal sequence found: " + shares, ha="center", fontsize=8)
    fig.tight_layout(rect=(0, 0.04, 0.9, 0.93))
    tmp = args.out + ".tmp." + str(os.getpid()) + ".png"
    try:
        fig.savefig(tmp, metadata={"Software": None})
        os.replace(tmp, args.out)
    except OSError as e:
        if os.path.exists(tmp):
            os.remove(tmp)
        fail(f"{args.out}: cannot write: {e.strerror}")


if __name__ == "__main__":
    main()
