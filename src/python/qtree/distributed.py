"""qtree on Dask: the motion layer's questions answered on workers.

    from distributed import Client
    import qtree, qtree.distributed
    client = Client()                                   # or Client("tcp://scheduler:8786")
    scene = qtree.Scene.load("scenes/scenario2.yaml")
    oracle = qtree.distributed.Oracle(scene, client)
    print(qtree.analyze(oracle.problem()))              # as `qtree scene analyze --proof physics`

Each worker process keeps one world per scene (and its prefix states, as the in-process oracle
does); a batch of questions (the exhaustive analysis asks one per prefix, or
one per level: ``analysis_batches``; the proofs one per round) is cut by prefix. A prefix's
questions are spread evenly over the workers, the first share sent to the worker that executed
the prefix's last move when there is one (it holds the state); in a batch of at least one
prefix per worker each prefix's questions stay together, sent to that worker. Answers are
deterministic, so the counts, the plans and the
JSON are those of the in-process oracle for any number of workers; a worker that dies has its
groups run again elsewhere by Dask. The scene's file (and its meshes) must be readable at the
same path on every worker (a shared folder, or the same checkout).
"""

import os
import time

import qtree
from qtree import _qtree

# per worker process: the scene oracles by (scene text, base folder, no_physics)
_ORACLES = {}


def _worker_oracle(text, label, base_dir, no_physics):
    key = (text, base_dir, no_physics)
    oracle = _ORACLES.get(key)
    if oracle is None:
        scene = _qtree.Scene.from_string(text, label, base_dir)
        # with physics each move's frames are recorded, as a cache keeps them
        oracle = _qtree.scene_oracle(scene, no_physics, 1, record=not no_physics)
        _ORACLES[key] = oracle
    return oracle


def answer_group(text, label, base_dir, no_physics, questions):
    """On a worker: the answers to [(object, prefix), ...] as (feasible, reason, blockers), and
    the motion records of the feasible moves (JSON, '' when none)."""
    oracle = _worker_oracle(text, label, base_dir, no_physics)
    answers = [(a.feasible, a.reason, a.blockers) for a in oracle.ask_many(questions)]
    reached = [list(prefix) + [obj] for (obj, prefix), a in zip(questions, answers) if a[0]]
    return answers, oracle.extra_of(reached) if reached and not no_physics else ""


class Oracle:
    """The motion layer of `scene` on the workers of `client` (a distributed.Client).

    Keywords: no_physics (the kinematic layer), group (questions per task; default: a prefix's
    questions spread evenly over the workers). ``problem()`` is what qtree.plan / qtree.analyze take;
    ``save_cache(path)`` writes the answers, and with physics the workers' motion records of the
    feasible moves (recorded as the in-process oracle with a cache records them), in the format
    ``--cache`` reads.
    """

    def __init__(self, scene, client, no_physics=False, group=None):
        self.scene = scene
        self.client = client
        self.no_physics = bool(no_physics)
        self.group = group
        with open(scene.file) as f:
            self._text = f.read()
        self._base = os.path.dirname(os.path.abspath(scene.file))
        self._label = scene.file
        # the in-process oracle's key, so that a cache written here is read by `qtree --cache`
        local = _qtree.scene_oracle(scene._native, self.no_physics, 1)
        self._holder = {}  # prefix (tuple) -> the worker that answered the move reaching it
        self.tasks = 0
        # every batch asked: (questions, tasks, seconds from submitting to the last answer)
        self.batches = []
        self.native = _qtree.PythonOracle(self._ask, scene.obstacles, scene.target, "dask", self._ask_many,
                                          local.content_hash())

    def _ask(self, obj, prefix):
        return self._ask_many([(obj, prefix)])[0]

    def _groups(self, questions):
        by_prefix = {}
        for i, (obj, prefix) in enumerate(questions):
            by_prefix.setdefault(tuple(prefix), []).append(i)
        groups = []
        workers = max(1, len(self.client.scheduler_info().get("workers", {})))
        for prefix, indices in by_prefix.items():
            # a prefix's questions spread over the workers (each brings its world to the prefix),
            # or, when the batch holds a prefix for every worker (an analysis by levels), kept
            # together for the worker that holds the prefix
            size = self.group or (len(indices) if len(by_prefix) >= workers else -(-len(indices) // workers))
            for k in range(0, len(indices), size):
                groups.append((prefix, indices[k:k + size]))
        return groups

    def _ask_many(self, questions):
        questions = [(obj, list(prefix)) for obj, prefix in questions]
        start = time.monotonic()
        futures = []
        groups = self._groups(questions)
        for prefix, indices in groups:
            # the worker holding the prefix's state (it answered the move that reached it)
            where = self._holder.get(prefix)
            placement = {"workers": [where], "allow_other_workers": True} if where else {}
            futures.append(self.client.submit(
                answer_group, self._text, self._label, self._base, self.no_physics,
                [questions[i] for i in indices], pure=False, **placement))
        self.tasks += len(futures)
        results = self.client.gather(futures)
        answers = [None] * len(questions)
        for (prefix, indices), future, (result, records) in zip(groups, futures, results):
            worker = self._worker_of(future)
            self.native.add_extra(records)
            for i, (feasible, reason, blockers) in zip(indices, result):
                answers[i] = {"feasible": feasible, "reason": reason, "blockers": blockers}
                if feasible and worker:
                    self._holder[prefix + (questions[i][0],)] = worker
        self.batches.append((len(questions), len(futures), time.monotonic() - start))
        return answers

    def _worker_of(self, future):
        try:
            who = self.client.who_has([future])
            held = who.get(future.key) or ()
            return held[0] if held else None
        except Exception:  # noqa: BLE001 - placement is a hint only
            return None

    def problem(self):
        """The problem to plan or analyze on: its JSON names the scene and the oracle's kind."""
        return qtree.Problem.of_oracle(self.native, self._label, "kinematic" if self.no_physics else "physics")

    def save_cache(self, path):
        self.native.save_cache(os.fspath(path))
