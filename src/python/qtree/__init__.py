"""qtree: task-and-motion planning to grasp a target out of clutter.

The Python face of qtree's C++ API (src/api): the same functions the ``qtree`` executable calls.

    import qtree
    scene = qtree.Scene.load("scenes/scenario1.yaml")
    print(scene.relocate("O3", after=[], no_physics=True))
    plan = qtree.plan(scene, policy="search")
    print(plan)               # what `qtree plan` prints
    plan.to_json()            # what `qtree plan --json` prints

Every option is a keyword with the C++ default (``qtree.PlanOptions().fields`` lists them).
Bad input raises ``qtree.SceneError`` (file, line and what was expected in ``.problems``).
"""

import os
import sys

try:  # Debian's numpy, for a Python of Debian's version installed elsewhere (pyenv)
    import numpy  # noqa: F401
except ImportError:
    _debian = "/usr/lib/python3/dist-packages"
    if sys.version_info[:2] == (3, 11) and os.path.isdir(os.path.join(_debian, "numpy")):
        sys.path.append(_debian)

from . import _qtree
from ._qtree import (  # noqa: F401
    AnalysisResult, BenchOptions, BenchResult, Certificate, FeasibilityOracle, LimitReached, PlanOptions,
    PlanResult, PlanStep, Problem, Progress, RelocateOptions, RelocationAnswer, RenderOptions, RenderResult, RunResult,
    SceneError, SceneReport, Stage, TrajectoryOptions, TrajectoryResult, build_info, data_dir, __version__,
)



def _fields_of_json(cls):
    """Every field of the result's JSON (what the CLI prints) also an attribute of it."""

    def __getattr__(self, name):
        if not name.startswith("_"):
            d = self.to_dict()
            if name in d:
                return d[name]
        raise AttributeError(f"'{cls.__name__}' object has no attribute '{name}'")

    cls.__getattr__ = __getattr__
    cls.__repr__ = lambda self: f"<qtree.{cls.__name__} {str(self).splitlines()[0] if str(self) else ''}>"


for _cls in (PlanResult, AnalysisResult, RelocationAnswer, SceneReport):
    _fields_of_json(_cls)

__all__ = [
    "Scene", "SceneError", "LimitReached", "Oracle", "Answer", "Problem", "load_synthetic", "plan", "analyze",
    "bench", "render", "run", "execute", "export_trajectory", "check", "PlanOptions", "BenchOptions", "RenderOptions",
    "RelocateOptions", "TrajectoryOptions", "data_dir",
]


def _options(cls, kwargs, what):
    """An options struct of `cls` with the keywords set (TypeError naming an unknown one)."""
    o = cls()
    for key, value in kwargs.items():
        if key not in cls.fields:
            raise TypeError(f"{what}() got an unexpected keyword '{key}' (expected one of {', '.join(cls.fields)})")
        setattr(o, key, value)
    return o


class Scene:
    """A checked scene (``Scene.load(path)`` or ``Scene.from_string(yaml)``)."""

    def __init__(self, native):
        self._native = native

    @staticmethod
    def load(path):
        """Reads and checks a scene file; raises SceneError naming the file and line."""
        return Scene(_qtree.Scene.load(os.fspath(path)))

    @staticmethod
    def from_string(yaml, label="<string>", base_dir="."):
        """A scene from its YAML text (relative mesh paths start at base_dir)."""
        return Scene(_qtree.Scene.from_string(yaml, label, os.fspath(base_dir)))

    name = property(lambda self: self._native.name)
    file = property(lambda self: self._native.file)
    target = property(lambda self: self._native.target)
    obstacles = property(lambda self: self._native.obstacles)
    fixtures = property(lambda self: self._native.fixtures)

    def to_yaml(self, comment=""):
        return self._native.to_yaml(comment)

    def check(self):
        """Settles the scene for a second: how every object rests (SceneReport)."""
        return _qtree.check(self._native)

    def relocate(self, object, after=(), **options):
        """Asks the motion layer to relocate `object` after the objects of `after` (in order).

        Keywords: no_physics (plan and STPIK-check only), record_fps (keep the motion's frames).
        """
        return _qtree.relocate(self._native, object, list(after), _options(RelocateOptions, options, "relocate"))

    def __repr__(self):
        return repr(self._native)


class Answer:
    """What a Python oracle may return: feasible, and when not, why and the blocker sets."""

    def __init__(self, feasible, reason="", blockers=()):
        self.feasible = bool(feasible)
        self.reason = reason
        self.blockers = [list(b) for b in blockers]

    def __repr__(self):
        return f"Answer(feasible={self.feasible}, reason={self.reason!r}, blockers={self.blockers!r})"


def Oracle(ask, obstacles, target, name="python"):
    """A feasibility oracle from a callable ``ask(object, prefix)``.

    ``ask`` returns a bool, a dict or an object with ``feasible`` (and optionally ``reason`` and
    ``blockers``: sets of objects whose relocation would open the move). Every planner takes it:
    ``qtree.plan(qtree.Oracle(ask, ["A", "B"], "T"), policy="search")``. ``name`` keys its cache.
    """
    return _qtree.PythonOracle(ask, list(obstacles), target, name)


def load_synthetic(path):
    """A synthetic problem file (scenes/synthetic/*.yaml) as a problem to plan on."""
    return Problem.load_synthetic(os.fspath(path))


def _problem(x):
    if isinstance(x, Problem):
        return x
    if isinstance(x, Scene):
        return Problem.of_scene(x._native)
    if isinstance(x, _qtree.Scene):
        return Problem.of_scene(x)
    if isinstance(x, FeasibilityOracle):
        return Problem.of_oracle(x, "python")
    raise TypeError(f"expected a qtree.Scene, a problem (load_synthetic) or an oracle (qtree.Oracle), got {type(x).__name__}")


def _quiet(options):
    """A library call prints no progress unless asked (``quiet=False``: on stderr, as the CLI)."""
    return {"quiet": True, **options}


def _html(text):
    return (str(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;"))


def _svg_of_dot(dot):
    """The DOT text laid out by Graphviz as inline SVG, or the text itself when dot is missing."""
    import shutil
    import subprocess
    if not dot:
        return ""
    exe = shutil.which("dot")
    if exe is not None:
        out = subprocess.run([exe, "-Tsvg"], input=dot, capture_output=True, text=True)
        if out.returncode == 0 and "<svg" in out.stdout:
            return out.stdout[out.stdout.index("<svg"):]
    return "<pre>" + _html(dot) + "</pre>"


def _plan_html(plan):
    """A plan in a notebook: its sequence, its certificate, the search as its SVG."""
    c = plan.certificate
    proof = f"proven optimal ({_html(c.method)})" if plan.found and c.proven else "not proven"
    if c.assumptions:
        proof += ", assuming " + _html(", ".join(c.assumptions))
    rows = [("sequence", " &rarr; ".join(_html(n) for n in plan.sequence) or "(none)"),
            ("found", str(plan.found)), ("certificate", proof),
            ("lower bound", str(c.lower_bound)), ("oracle calls", str(plan.oracle_calls))]
    table = "".join(f"<tr><th style='text-align:left'>{k}</th><td>{v}</td></tr>" for k, v in rows)
    return f"<div><table>{table}</table>{_svg_of_dot(plan.tree_dot)}</div>"


def _answer_html(answer):
    """A relocation answer in a notebook: the verdict, why, the blockers, the margins."""
    head = f"<b>{_html(answer.object)}</b> after {_html(', '.join(answer.after) or 'nothing')}: "
    head += "feasible" if answer.feasible else f"refused ({_html(answer.reason)}: {_html(answer.detail)})"
    blockers = "".join(f"<li>blocked until {_html(' + '.join(b))}</li>" for b in answer.blockers)
    margins = "".join(f"<tr><td>{_html(n)}</td><td>{m.value:g}</td><td>{'&ge;' if m.at_least else ''}{m.limit:g}</td></tr>"
                      for n, m in answer.margins.items())
    if margins:
        margins = "<table><tr><th>margin</th><th>value</th><th>limit</th></tr>" + margins + "</table>"
    return f"<div><p>{head}</p><ul>{blockers}</ul>{margins}</div>"


def _analysis_html(analysis):
    """An analysis in a notebook: the optimum and the counts of Eq. 7."""
    rows = [("optimum", " &rarr; ".join(_html(n) for n in analysis.optimal) or "(none)"),
            ("level", str(analysis.optimal_level)), ("optimal sequences (xi*)", str(analysis.optimal_sequences)),
            ("feasible sequences (xi)", str(analysis.feasible_sequences)), ("xi_t", f"{analysis.xi_t:g}"),
            ("method", _html(analysis.method)), ("oracle", _html(analysis.oracle))]
    table = "".join(f"<tr><th style='text-align:left'>{k}</th><td>{v}</td></tr>" for k, v in rows)
    return f"<div><table>{table}</table></div>"


def _keyframes_html(result):
    """A drawing in a notebook: its keyframes sheet, inline."""
    import base64
    folder = getattr(result, "out_dir", "") or getattr(getattr(result, "render", None), "out_dir", "")
    path = os.path.join(folder, "keyframes.png")
    if not folder or not os.path.exists(path):
        return f"<p>{_html(str(result))}</p>"
    with open(path, "rb") as f:
        data = base64.b64encode(f.read()).decode("ascii")
    return f"<div><p>{_html(folder)}</p><img src='data:image/png;base64,{data}' alt='keyframes'></div>"


PlanResult._repr_html_ = _plan_html
RelocationAnswer._repr_html_ = _answer_html
AnalysisResult._repr_html_ = _analysis_html
RenderResult._repr_html_ = _keyframes_html
RunResult._repr_html_ = lambda r: _keyframes_html(r) if r.plan.found else _plan_html(r.plan)


class ProgressBar:
    """Shows a long call's progress on one line of a stream (stderr by default), rewritten in
    place: the stage, its figures and the elapsed time. ``qtree.plan(scene, progress=True)``
    uses one; any callable taking a ``qtree.Progress`` does as well."""

    def __init__(self, stream=None, width=72):
        self.stream = stream if stream is not None else sys.stderr
        self.width = width
        self.events = 0

    def __call__(self, event):
        self.events += 1
        if event.stage == "training":
            figures = f"episode {event.episode}  calls {event.oracle_calls}  eps {event.epsilon:.3f}"
        elif event.stage == "search":
            figures = f"round {event.round}  calls {event.oracle_calls}  bound {event.lower_bound}"
        elif event.stage == "analyze":
            figures = f"calls {event.oracle_calls}  sequences {event.feasible_sequences}  best {event.best_level}"
        else:
            figures = event.text.strip()
        line = f"{event.stage:>8} |{'=' * min(20, self.events % 21):<20}| {figures}  {event.seconds:.1f} s"
        self.stream.write("\r" + line[: self.width].ljust(self.width))
        if event.done:
            self.stream.write("\n")
        self.stream.flush()


def _with_progress(o, progress):
    """Options `o` telling `progress`: a callable, True (a ProgressBar on stderr) or None."""
    if progress is True:
        progress = ProgressBar()
    if progress is not None and progress is not False:
        if not callable(progress):
            raise TypeError(f"progress: expected a callable taking a qtree.Progress, or True, got {type(progress).__name__}")
        o.progress = progress
    return o


def plan(problem, progress=None, **options):
    """Plans on a scene, a synthetic problem or an oracle (PlanResult).

    Keywords are PlanOptions' fields: policy ("search", "heg", "hlrnd", "lrnd", "rnd", "bheg"),
    seed, max_episodes, no_physics, cache, time_limit, ... ``progress``: a callable hearing each
    progress event (a ``qtree.Progress``: the search's rounds, the training's episodes), or True
    for a ``ProgressBar``.
    """
    o = _with_progress(_options(PlanOptions, _quiet(options), "plan"), progress)
    return _qtree.plan(_problem(problem), o)


def analyze(problem, progress=None, **options):
    """The exhaustive analysis: the optimum, xi*, xi and xi_t (AnalysisResult); ``progress`` as
    for plan."""
    o = _with_progress(_options(PlanOptions, _quiet(options), "analyze"), progress)
    return _qtree.analyze(_problem(problem), o)


def bench(problem, progress=None, **options):
    """Repeated trainings per policy (BenchResult; str() is qtree bench's table); ``progress``
    as for plan."""
    o = _with_progress(_options(BenchOptions, _quiet(options), "bench"), progress)
    return _qtree.bench(_problem(problem), o)


def check(scene):
    """Settles a scene for a second and reports how every object rests."""
    return scene.check()


def render(scene, plan, out, progress=None, **options):
    """Draws a plan (a PlanResult made on this scene, or a plan file) into the folder `out`;
    ``progress`` as for plan."""
    o = _with_progress(_options(RenderOptions, _quiet(options), "render"), progress)
    if isinstance(plan, PlanResult):
        return _qtree.render_plan(scene._native, plan, os.fspath(out), o)
    return _qtree.render_file(scene._native, os.fspath(plan), os.fspath(out), o)


def export_trajectory(scene, plan, out, **options):
    """Executes the plan file `plan` again in physics and writes each move's timed joint path
    into the folder `out` (trajectory.json, trajectory.csv; TrajectoryResult; as qtree export
    --trajectory): ``rate`` samples per second (100 by default)."""
    o = _options(TrajectoryOptions, _quiet(options), "export_trajectory")
    return _qtree.export_trajectory(scene._native, os.fspath(plan), os.fspath(out), o)


def execute(scene, world_seed=1, reality=1.0, max_replans=3, quiet=True, robust=0, min_success=0.0,
            plan_world_seed=1000):
    """Runs the scene's plan in its perturbed world `world_seed` (the scene's uncertainty times
    `reality`), which the planner never sees: the table observed after each move, planned again
    when a move is refused or the table deviates (ExecutionRecord; as qtree execute). With
    `robust` K, every plan is judged in K perturbed worlds of the believed table (seeds from
    `plan_world_seed`), and with `min_success` its fragile moves refused (as qtree plan --robust)."""
    return _qtree.execute(scene._native, world_seed, reality, max_replans, quiet, robust, min_success,
                          plan_world_seed)


def run(scene, out="", quiet=True, progress=None, robust=1, world_seed=1):
    """The main job: check, plan with the blocker-guided search on physics, render into `out`
    (progress on stderr with quiet=False; the planning's events to ``progress``, as for plan).
    While the plan is drawn, its moves are executed again in ``robust`` perturbed worlds (seeds
    ``world_seed`` on): each step's robust_held / robust_worlds (0: none)."""
    if progress is True:
        progress = ProgressBar()
    return _qtree.run(scene._native, os.fspath(out), quiet, progress, robust, world_seed)
