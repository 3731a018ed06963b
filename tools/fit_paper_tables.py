#!/usr/bin/env python3
"""Fit a synthetic problem to one of the paper's Tables 1-3.

The paper's scenes are not published; it states, per scenario, the number of obstacles N, the
number of feasible sequences xi and that the optimum is unique at level L. This tool draws
problems of that structure (access sets: a chain of L - 1 obstacles the target waits for, the
other obstacles attached to the chain, to each other or never relocatable, the target with an
optional longer alternative), keeps those whose exhaustive count gives exactly xi and a unique
optimum at level L, and trains the paper's three learning policies on each (Algorithm 1, alpha
0.5, gamma 0.9, eps_0 1, eps_min 1e-4, Ep_max 5000, the published parameters) for each choice the
paper leaves open in the steady-state test of Eq. 10-11: the number of consecutive steady episodes
(the window) and the threshold beta. It prints the fit closest to the table's nine numbers
(episodes, MP calls and 1st* for LRND, H-LRND and H-eps-greedy), each with its relative error,
RND's optimal share beside the paper's, and writes the problem.

  tools/fit_paper_tables.py --table paper1 [--candidates 60] [--seed 1] [--out fit.yaml]

Screening trains 10 seeds per policy; the closest candidates are trained again on 50 seeds (the
paper's count) for every window. Deterministic for a seed.
"""
import argparse
import itertools
import math
import os
import random
import sys
import tempfile

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.environ.get("QTREE_BUILD", os.path.join(TOP, "build")), "python"))

import qtree  # noqa: E402

# The paper's tables (episodes, MP calls, 1st*) per policy, and the structure it states.
TABLES = {
    "paper1": {"N": 5, "xi": 10, "level": 4, "rnd_optimal": 0.60,
               "rows": {"lrnd": (144, 42, 20), "hlrnd": (119, 37, 18), "heg": (115, 34, 16)}},
    "paper2": {"N": 10, "xi": 20, "level": 5, "rnd_optimal": None,
               "rows": {"lrnd": (1079, 236, 96), "hlrnd": (1007, 218, 77), "heg": (717, 188, 74)}},
    "paper3": {"N": 15, "xi": 20, "level": 6, "rnd_optimal": None,
               "rows": {"lrnd": (3496, 665, 181), "hlrnd": (2868, 588, 160), "heg": (1189, 331, 156)}},
}
POLICIES = ("lrnd", "hlrnd", "heg")
WINDOWS = (1, 2, 3, 5, 10, 20, 50, 100)
BETAS = (1e-3, 0.01, 0.1, 0.5, 1.0, 2.0, 5.0)
MAX_PREFIXES = 50000


def count(access, objects, target, cap=MAX_PREFIXES):
    """(xi, sequences at the shortest level, that level, feasible prefixes, the tree's edges) by
    depth-first search; the edges are every action at every feasible prefix, the MP calls of a
    training that asks them all."""
    xi, best, at_best, prefixes, edges = 0, None, 0, 0, 0

    def ok(x, done):
        return any(all(n in done for n in alt) for alt in access.get(x, []))

    def walk(seq, done):
        nonlocal xi, best, at_best, prefixes, edges
        prefixes += 1
        edges += len(objects) + 1 - len(done)
        if prefixes > cap:
            raise OverflowError
        if ok(target, done):
            xi += 1
            level = len(seq) + 1
            if best is None or level < best:
                best, at_best = level, 1
            elif level == best:
                at_best += 1
        for x in objects:
            if x not in done and ok(x, done):
                done.add(x)
                seq.append(x)
                walk(seq, done)
                seq.pop()
                done.discard(x)

    walk([], set())
    return xi, at_best, best, prefixes, edges


def draw(rng, n, level):
    """A random problem of the paper's shape: access sets by object. The target waits for a chain
    of level - 1 obstacles; sometimes also, as a longer way, for the end of a second chain drawn
    from the others; the rest are never relocatable or wait for one or two objects."""
    objects = ["O%d" % (i + 1) for i in range(n)]
    chain = objects[:level - 1]
    rest = objects[level - 1:]
    access = {chain[0]: [[]]}
    for a, b in zip(chain, chain[1:]):
        access[b] = [[a]]
    access["T"] = [[chain[-1]]]
    second = []
    if len(rest) >= 3 and rng.random() < 0.6:
        second = rng.sample(rest, rng.randint(min(3, len(rest)), min(len(rest), level + 3)))
        start = rng.choice([[]] + [[c] for c in chain])
        access[second[0]] = [start]
        for a, b in zip(second, second[1:]):
            access[b] = [[a]]
        access["T"].append([second[-1]])
    for x in rest:
        if x in second:
            continue
        if rng.random() < 0.35:
            continue  # never relocatable
        pool = [o for o in objects if o != x]
        alternatives = []
        for _ in range(1 if rng.random() < 0.7 else 2):
            size = rng.choice((1, 1, 2))
            alternatives.append(sorted(rng.sample(pool, size)))
        access[x] = alternatives
    return objects, access


def to_yaml(objects, access, header):
    lines = ["# " + h for h in header] + ["target: T", "objects: [%s]" % ", ".join(objects), "access:"]
    for x in objects + ["T"]:
        if x in access:
            lines.append("  %s: [%s]" % (x, ", ".join("[%s]" % ", ".join(a) for a in access[x])))
    return "\n".join(lines) + "\n"


def measure(path, runs, window, beta, policies=POLICIES, order="backward"):
    """50-seed (or `runs`) means per policy: (episodes, MP calls, 1st*), and the optimal shares."""
    problem = qtree.load_synthetic(path)
    result = qtree.bench(problem, runs=runs, policies=list(policies), steady_episodes=window, beta=beta,
                         update_order=order, quiet=True)
    rows = [line.split(",") for line in result.csv().strip().splitlines()[1:]]
    out = {}
    for policy in policies:
        mine = [r for r in rows if r[0] == policy]
        firsts = [float(r[4]) for r in mine if float(r[4]) >= 0]
        out[policy] = (sum(float(r[2]) for r in mine) / len(mine), sum(float(r[3]) for r in mine) / len(mine),
                       sum(firsts) / len(firsts) if firsts else float("nan"),
                       sum(int(r[5]) for r in mine) / len(mine))
    return out


def error(means, table):
    """The mean relative error over the nine numbers (nan counts as 1)."""
    errs = []
    for policy, paper in table["rows"].items():
        for got, want in zip(means[policy][:3], paper):
            errs.append(1.0 if math.isnan(got) else abs(got - want) / want)
    return sum(errs) / len(errs), max(errs)


def candidates(table, k, seed, include, seconds=300.0, size=(0.9, 1.6)):
    """Up to k problems of the table's structure (plus the files given), as YAML texts, drawn for
    at most `seconds`. The tree is sized for the table: LRND asks nearly every edge before it
    stops, so a tree of 0.9-1.6 times its MP calls (N = 5: every tree drawn of the structure has
    the same 49 edges, so no size filter there)."""
    import time
    rng = random.Random(seed)
    out, tried, start = [], 0, time.monotonic()
    for path in include:
        with open(path) as f:
            out.append((path, f.read()))
    lrnd_calls = table["rows"]["lrnd"][1]
    sizes = []
    while len(out) < k + len(include) and time.monotonic() - start < seconds:
        tried += 1
        objects, access = draw(rng, table["N"], table["level"])
        try:
            xi, unique, level, prefixes, edges = count(access, objects, "T", cap=4000)
        except OverflowError:
            continue
        if xi != table["xi"] or level != table["level"] or unique != 1:
            continue
        sizes.append(edges)
        if table["N"] > 5 and not lrnd_calls * size[0] <= edges <= lrnd_calls * size[1]:
            continue
        header = ["fitted to the paper's %s by tools/fit_paper_tables.py (draw %d, seed %d)" % (table["name"], tried, seed),
                  "N = %d, xi = %d, unique optimum at level %d, %d feasible prefixes, %d edges"
                  % (table["N"], xi, level, prefixes, edges)]
        out.append(("draw %d" % tried, to_yaml(objects, access, header)))
    if sizes:
        print("%s: %d draws, %d of the structure, their trees %d to %d edges (LRND's calls: %d)"
              % (table["name"], tried, len(sizes), min(sizes), max(sizes), lrnd_calls), file=sys.stderr)
    return out, tried


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--table", choices=sorted(TABLES), help="one of the paper's tables")
    ap.add_argument("--table-file", help="or a table of your own: YAML with N, xi, level and rows {policy: [episodes, calls, 1st*]}")
    ap.add_argument("--candidates", type=int, default=60, help="problems of the structure to screen")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--screen-runs", type=int, default=10)
    ap.add_argument("--runs", type=int, default=50)
    ap.add_argument("--keep", type=int, default=4, help="screened candidates trained again on --runs seeds")
    ap.add_argument("--include", action="append", default=[], help="also try this synthetic file")
    ap.add_argument("--seconds", type=float, default=300.0, help="time to draw candidates")
    ap.add_argument("--size", default="0.9,1.6", help="the tree's edges, as a range of LRND's published calls")
    ap.add_argument("--windows", default=",".join(map(str, WINDOWS)))
    ap.add_argument("--betas", default=",".join(map(str, BETAS)))
    ap.add_argument("--out", help="write the best fit's problem here")
    args = ap.parse_args()
    if (args.table is None) == (args.table_file is None):
        ap.error("give --table or --table-file")
    if args.table_file:
        import yaml
        with open(args.table_file) as f:
            t = yaml.safe_load(f)
        try:
            table = {"N": int(t["N"]), "xi": int(t["xi"]), "level": int(t["level"]), "rnd_optimal": t.get("rnd_optimal"),
                     "rows": {p: tuple(float(x) for x in t["rows"][p]) for p in POLICIES},
                     "name": os.path.basename(args.table_file)}
        except (KeyError, TypeError, ValueError) as e:
            print("error: %s: expected N, xi, level and rows for %s (%s)" % (args.table_file, ", ".join(POLICIES), e),
                  file=sys.stderr)
            return 2
    else:
        table = dict(TABLES[args.table], name=args.table)
    windows = [int(w) for w in args.windows.split(",")]
    betas = [float(b) for b in args.betas.split(",")]
    found, tried = candidates(table, args.candidates, args.seed, args.include, args.seconds,
                              tuple(float(x) for x in args.size.split(",")))
    print("%s: %d problems of the structure (N %d, xi %d, unique optimum at level %d, sized) from %d draws"
          % (args.table, len(found), table["N"], table["xi"], table["level"], tried), file=sys.stderr)
    if not found:
        print("no problem of the structure was drawn", file=sys.stderr)
        return 1
    with tempfile.TemporaryDirectory() as tmp:
        paths = []
        for i, (label, text) in enumerate(found):
            path = os.path.join(tmp, "c%d.yaml" % i)
            with open(path, "w") as f:
                f.write(text)
            paths.append((label, path, text))
        screened = []
        for (label, path, text), window, beta in itertools.product(paths, windows, betas):
            e = error(measure(path, args.screen_runs, window, beta), table)
            screened.append((e[0], label, path, text, window, beta))
        screened.sort(key=lambda s: (s[0], s[1], s[4]))
        best = None
        for _, label, path, text, window, beta in screened[:args.keep]:
            means = measure(path, args.runs, window, beta)
            e = error(means, table)
            print("  %-12s window %3d beta %-5g: mean error %.1f %%, worst %.1f %%" % (label, window, beta, 100 * e[0], 100 * e[1]),
                  file=sys.stderr)
            if best is None or e < best[0]:
                best = (e, label, path, text, window, beta, means)
        e, label, path, text, window, beta, means = best
        rnd = measure(path, args.runs, window, beta, ("rnd",))["rnd"][3]
    print("%s fit: %s, steady state after %d episodes with |dQbar| <= %g (%d seeds)" % (table["name"], label, window, beta, args.runs))
    print("%-8s %22s %22s %22s" % ("policy", "episodes", "MP calls", "1st*"))
    for policy in POLICIES:
        cells = []
        for got, want in zip(means[policy][:3], table["rows"][policy]):
            cells.append("%7.1f / %5d %+5.0f%%" % (got, want, 100 * (got - want) / want))
        print("%-8s %22s %22s %22s" % ((policy,) + tuple(cells)))
    order = all(means["heg"][i] <= min(means["lrnd"][i], means["hlrnd"][i]) for i in (0, 1))
    print("mean relative error %.1f %%, worst %.1f %%; H-eps-greedy fewest episodes and calls: %s"
          % (100 * e[0], 100 * e[1], "yes" if order else "no"))
    paper_rnd = table["rnd_optimal"]
    print("RND optimal in %.0f %% of the seeds%s" % (100 * rnd, "" if paper_rnd is None else
                                                     " (the paper: %.0f %%)" % (100 * paper_rnd)))
    if args.out:
        body = [line for line in text.splitlines() if not line.startswith("#") and not line.startswith("paper:")]
        head = [line for line in text.splitlines() if line.startswith("#") and "figures (" not in line
                and "steady-state window" not in line]
        figures = "; ".join("%s %.1f %.1f %.1f" % ((p,) + tuple(means[p][:3])) for p in POLICIES)
        head.append("# figures (%d seeds, --steady-episodes %d --beta %g): %s" % (args.runs, window, beta, figures))
        head.append("# mean relative error to the paper's %.1f %%, worst %.1f %%" % (100 * e[0], 100 * e[1]))
        rows = ", ".join("%s: [%s]" % (p, ", ".join("%g" % x for x in table["rows"][p])) for p in POLICIES)
        with open(args.out, "w") as f:
            f.write("\n".join(head + ["paper: {%s}" % rows] + body) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
