#!/usr/bin/python3
"""Plans against the world as it is: over scenes and reality seeds, how often the target is
reached when a plan runs in a perturbed world the planner never sees (`qtree execute`), by mode:
the nominal plan open loop (no replan), the robust plan open loop (every move judged in --robust
K perturbed worlds of the believed table, those holding in fewer than --min-success refused as
fragile), and each with replanning (up to --max-replans plans after the first, from the table
observed after a deviation). For each world it also asks whether any sequence exists there at
all (`qtree plan` on the world written by `qtree scene perturb`), since a world where none does
cannot be reached by any mode. Generated tables (--generate N: `qtree scene generate --obstacles
O --level L --seed s`, s = 1..N) join the scenes given.

Prints a table per scene and mode: reached / runs, among the worlds where a sequence exists,
the mean relocations executed and the mean seconds; each run that did not reach, with why, on
stderr. --csv writes every run; --plot draws the success rates (matplotlib).

Usage: bench_robust.py [--scenes S.yaml,...] [--generate N] [--obstacles 6] [--level 3]
                       [--seeds 1-20 | --seeds 1,2,3] [--modes nominal,robust,nominal+replan,robust+replan]
                       [--robust 6] [--min-success 0.9] [--reality 1] [--max-replans 3]
                       [--jobs 2] [--qtree build/qtree] [--dir DIR] [--csv FILE] [--plot FILE.png]
Progress on stderr, the table on stdout. Exit codes: 0 done, 2 bad input.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import sys
import tempfile
import time

from tool_args import fail, numbers

MODES = ("nominal", "robust", "nominal+replan", "robust+replan")


def seeds_of(text):
    """1-20 or 1,2,3."""
    if "-" in text and "," not in text:
        lo, _, hi = text.partition("-")
        try:
            lo, hi = int(lo), int(hi)
        except ValueError:
            fail(f"--seeds: expected FIRST-LAST or integers separated by commas, got '{text}'")
        if lo < 1 or hi < lo:
            fail(f"--seeds: expected 1 <= FIRST <= LAST, got '{text}'")
        return list(range(lo, hi + 1))
    return numbers(text, "seeds", positive=True)


def run(cmd):
    """A command's exit code, stdout and stderr, and its wall time."""
    t = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr, time.monotonic() - t


def execute(a, scene, seed, mode):
    """One run of `qtree execute`: the row of the CSV."""
    cmd = [a.qtree, "execute", scene, "--world-seed", str(seed), "--reality", str(a.reality), "--json", "--quiet",
           "--max-replans", str(a.max_replans if mode.endswith("+replan") else 0)]
    if mode.startswith("robust"):
        cmd += ["--robust", str(a.robust), "--min-success", str(a.min_success)]
    code, out, err, seconds = run(cmd)
    if code not in (0, 1):
        return {"scene": scene, "seed": seed, "mode": mode, "reached": False, "relocations": 0, "replans": 0,
                "seconds": round(seconds, 1), "why": "qtree execute failed: " + err.strip().splitlines()[-1]
                if err.strip() else f"exit {code}"}
    r = json.loads(out)
    return {"scene": scene, "seed": seed, "mode": mode, "reached": r["reached"],
            "relocations": sum(1 for m in r["moves"] if m["held"]), "replans": r["replans"],
            "seconds": round(seconds, 1), "why": r.get("stopped", "")}


def exists(a, scene, seed, folder):
    """Whether any sequence reaches the target in the world itself (planned knowing it)."""
    world = os.path.join(folder, f"{os.path.splitext(os.path.basename(scene))[0]}-w{seed}.yaml")
    code, _, err, _ = run([a.qtree, "scene", "perturb", scene, "--world-seed", str(seed), "--scale", str(a.reality),
                           "-o", world])
    if code != 0:
        fail(f"qtree scene perturb {scene}: {err.strip()}")
    code, out, err, _ = run([a.qtree, "plan", world, "--json", "--quiet"])
    if code not in (0, 1):
        fail(f"qtree plan {world}: {err.strip()}")
    return bool(json.loads(out)["found"])


def generated(a, folder):
    """The generated tables' files."""
    out = []
    for s in range(1, a.generate + 1):
        path = os.path.join(folder, f"gen_n{a.obstacles}_l{a.level}_s{s}.yaml")
        code, _, err, _ = run([a.qtree, "scene", "generate", "--obstacles", str(a.obstacles), "--level", str(a.level),
                               "--seed", str(s), "-o", path])
        if code != 0:
            fail(f"qtree scene generate --seed {s}: {err.strip()}")
        out.append(path)
    return out


def table(rows, worlds, scenes, modes):
    """The summary: per scene and mode, reached among all runs and among the worlds with a sequence."""
    lines = ["| scene | worlds with a sequence | " + " | ".join(modes) + " |",
             "|---|---|" + "---|" * len(modes)]
    for scene in scenes + ["all"]:
        mine = [r for r in rows if scene == "all" or r["scene"] == scene]
        keys = {(r["scene"], r["seed"]) for r in mine}
        feasible = sum(1 for k in keys if worlds[k])
        cells = []
        for mode in modes:
            runs = [r for r in mine if r["mode"] == mode]
            if not runs:
                cells.append("-")
                continue
            reached = sum(r["reached"] for r in runs)
            possible = sum(r["reached"] for r in runs if worlds[(r["scene"], r["seed"])])
            relocations = sum(r["relocations"] for r in runs) / len(runs)
            seconds = sum(r["seconds"] for r in runs) / len(runs)
            cells.append(f"{reached}/{len(runs)} ({possible}/{feasible} possible); {relocations:.1f} moves, {seconds:.0f} s")
        name = os.path.basename(scene) if scene != "all" else "**all**"
        lines.append(f"| {name} | {feasible}/{len(keys)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def plot(rows, worlds, scenes, modes, path):
    """Bars: the share of the runs reached among the worlds with a sequence, per scene and mode."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(max(6, 1.6 * len(scenes)), 4.0))
    width = 0.8 / len(modes)
    for i, mode in enumerate(modes):
        ys = []
        for scene in scenes:
            runs = [r for r in rows if r["scene"] == scene and r["mode"] == mode and worlds[(scene, r["seed"])]]
            ys.append(100.0 * sum(r["reached"] for r in runs) / len(runs) if runs else 0.0)
        ax.bar([k + i * width for k in range(len(scenes))], ys, width, label=mode)
    ax.set_xticks([k + 0.4 - width / 2 for k in range(len(scenes))])
    ax.set_xticklabels([os.path.splitext(os.path.basename(s))[0] for s in scenes], rotation=20)
    ax.set_ylabel("reached, of the worlds with a sequence (%)")
    ax.set_ylim(0, 105)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=len(modes))
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", default="")
    ap.add_argument("--generate", type=int, default=0)
    ap.add_argument("--obstacles", type=int, default=6)
    ap.add_argument("--level", type=int, default=3)
    ap.add_argument("--seeds", default="1-20")
    ap.add_argument("--modes", default=",".join(MODES))
    ap.add_argument("--robust", type=int, default=6)
    ap.add_argument("--min-success", type=float, default=0.9)
    ap.add_argument("--reality", type=float, default=1.0)
    ap.add_argument("--max-replans", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--qtree", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "qtree"))
    ap.add_argument("--dir")
    ap.add_argument("--csv")
    ap.add_argument("--plot")
    a = ap.parse_args()
    modes = [m for m in a.modes.split(",") if m]
    for m in modes:
        if m not in MODES:
            fail(f"--modes: '{m}' is not one of {', '.join(MODES)}")
    if a.generate < 0 or a.jobs < 1 or a.robust < 1 or not 0.0 <= a.min_success <= 1.0:
        fail("--generate at least 0, --jobs and --robust at least 1, --min-success 0 to 1")
    seeds = seeds_of(a.seeds)
    scenes = [s for s in a.scenes.split(",") if s]
    for s in scenes:
        if not os.path.isfile(s):
            fail(f"--scenes: no such file: {s}")
    if not os.access(a.qtree, os.X_OK):
        fail(f"--qtree: {a.qtree} is not an executable (build qtree first)")
    folder = a.dir or tempfile.mkdtemp(prefix="bench_robust_")
    os.makedirs(folder, exist_ok=True)
    scenes += generated(a, folder)
    if not scenes:
        fail("no scenes: give --scenes or --generate")
    worlds, rows = {}, []
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        asked = {pool.submit(exists, a, s, seed, folder): (s, seed) for s in scenes for seed in seeds}
        for f in concurrent.futures.as_completed(asked):
            worlds[asked[f]] = f.result()
        print(f"bench_robust: {sum(worlds.values())} of {len(worlds)} worlds have a sequence", file=sys.stderr)
        jobs = [pool.submit(execute, a, s, seed, m) for s in scenes for seed in seeds for m in modes]
        for k, f in enumerate(concurrent.futures.as_completed(jobs)):
            r = f.result()
            rows.append(r)
            state = "reached" if r["reached"] else "not reached: " + r["why"]
            print(f"bench_robust: {k + 1}/{len(jobs)} {os.path.basename(r['scene'])} seed {r['seed']} {r['mode']}: "
                  f"{state} ({r['seconds']} s)", file=sys.stderr)
    rows.sort(key=lambda r: (scenes.index(r["scene"]), r["seed"], modes.index(r["mode"])))
    for r in rows:
        r["sequence_exists"] = worlds[(r["scene"], r["seed"])]
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
    if a.plot:
        plot(rows, worlds, scenes, modes, a.plot)
    print(table(rows, worlds, scenes, modes))


if __name__ == "__main__":
    main()
