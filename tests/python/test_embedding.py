"""Tests for embedding: a qtree call leaves its host process as it found it (resource limits, C-level
signal dispositions, MuJoCo's hooks, the current folder, the umask, the environment, the threads,
and nothing printed unless asked), on every way out."""
import ctypes
import ctypes.util
import os
import resource
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

from conftest import TOP

import qtree

PAPER_N5 = os.path.join(TOP, "scenes", "synthetic", "paper_n5.yaml")
GEN_N40 = os.path.join(TOP, "scenes", "synthetic", "gen_n40_l10.yaml")
FREE = os.path.join(TOP, "scenes", "free_test.yaml")

LIBC = ctypes.CDLL(ctypes.util.find_library("c"), use_errno=True)
LIBC.setlocale.restype = ctypes.c_char_p
MUJOCO = ctypes.CDLL("libmujoco.so.2.2.2")  # the one qtree's module linked: one instance in the process


class SigAction(ctypes.Structure):
    """glibc's struct sigaction on Linux x86-64 and arm64."""
    _fields_ = [("handler", ctypes.c_void_p), ("mask", ctypes.c_ulong * 16), ("flags", ctypes.c_int),
                ("restorer", ctypes.c_void_p)]


def c_signal_dispositions():
    out = {}
    for sig in range(1, 32):
        a = SigAction()
        assert LIBC.sigaction(sig, None, ctypes.byref(a)) == 0
        out[sig] = (a.handler, a.flags, a.mask[0])  # the kernel fills the first 64 signals of the mask
    return out


def c_environment():
    env = ctypes.POINTER(ctypes.c_char_p).in_dll(ctypes.CDLL(None), "environ")
    out, k = [], 0
    while env[k] is not None:
        out.append(env[k])
        k += 1
    return sorted(out)


def hooks():
    return (ctypes.c_void_p.in_dll(MUJOCO, "mju_user_error").value,
            ctypes.c_void_p.in_dll(MUJOCO, "mju_user_warning").value)


def process_state():
    umask = os.umask(0o022)
    os.umask(umask)
    limits = {name: resource.getrlimit(getattr(resource, name)) for name in dir(resource) if name.startswith("RLIMIT_")}
    return {
        "rlimits": limits,
        "signals": c_signal_dispositions(),
        "python_signals": {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)},
        "mujoco_hooks": hooks(),
        "cwd": os.getcwd(),
        "locale": LIBC.setlocale(6, None),  # LC_ALL, as C sees it
        "umask": umask,
        "environ": dict(os.environ),
        "c_environ": c_environment(),
        "threads": sorted(t.ident for t in threading.enumerate()),
        "tasks": len(os.listdir("/proc/self/task")),
    }


# the host's own MuJoCo hooks, installed before any qtree call (as another MuJoCo user would)
HOST_ERRORS, HOST_WARNINGS = [], []
HOOK = ctypes.CFUNCTYPE(None, ctypes.c_char_p)
_host_error = HOOK(lambda msg: HOST_ERRORS.append(msg))
_host_warning = HOOK(lambda msg: HOST_WARNINGS.append(msg))


@pytest.fixture(autouse=True)
def host_hooks():
    before = hooks()
    ctypes.c_void_p.in_dll(MUJOCO, "mju_user_error").value = ctypes.cast(_host_error, ctypes.c_void_p).value
    ctypes.c_void_p.in_dll(MUJOCO, "mju_user_warning").value = ctypes.cast(_host_warning, ctypes.c_void_p).value
    yield
    ctypes.c_void_p.in_dll(MUJOCO, "mju_user_error").value = before[0]
    ctypes.c_void_p.in_dll(MUJOCO, "mju_user_warning").value = before[1]


def assert_unchanged(call, capfd):
    """Runs `call` and finds the process as it was; the host's MuJoCo hooks still get MuJoCo's
    errors and warnings; nothing printed."""
    capfd.readouterr()
    before = process_state()
    try:
        call()
    except (KeyboardInterrupt, RuntimeError, qtree.LimitReached):
        pass  # the ways out are part of what is checked
    after = process_state()
    # a worker thread just joined may still be listed in /proc for a moment (the kernel wakes
    # pthread_join before it has released the task): wait for it to go, a leaked one stays
    for _ in range(100):
        if after["tasks"] <= before["tasks"]:
            break
        time.sleep(0.01)
        after = process_state()
    for key in before:
        assert after[key] == before[key], key
    assert hooks() == (ctypes.cast(_host_error, ctypes.c_void_p).value,
                       ctypes.cast(_host_warning, ctypes.c_void_p).value)
    del HOST_ERRORS[:], HOST_WARNINGS[:]
    MUJOCO.mju_error(b"host error after the call")
    MUJOCO.mju_warning(b"host warning after the call")
    assert HOST_ERRORS == [b"host error after the call"]
    assert HOST_WARNINGS == [b"host warning after the call"]
    return capfd.readouterr()


def test_plan_leaves_the_process_as_it_found_it(capfd):
    out = assert_unchanged(lambda: qtree.plan(qtree.load_synthetic(PAPER_N5)), capfd)
    assert out.out == "" and out.err == ""  # no progress unless asked


def test_analyze_and_bench_leave_the_process_as_they_found_it(capfd):
    assert_unchanged(lambda: qtree.analyze(qtree.load_synthetic(PAPER_N5)), capfd)
    out = assert_unchanged(lambda: qtree.bench(qtree.load_synthetic(PAPER_N5), runs=2, threads=2), capfd)
    assert out.err == ""


def test_a_relocation_in_physics_leaves_the_process_as_it_found_it(capfd):
    scene = qtree.Scene.load(FREE)
    answers = []
    assert_unchanged(lambda: answers.append(scene.relocate("B")), capfd)
    assert answers[0].feasible and answers[0].physics


def test_render_and_run_leave_the_process_as_they_found_it(capfd, tmp_path):
    scene = qtree.Scene.load(FREE)
    plan = qtree.plan(scene)  # verified in physics: its moves can be replayed
    # the first drawing of a process starts the GL driver's own threads (Mesa's llvmpipe
    # rasterisers and queues), which the driver keeps for the process's life: drawn once first,
    # so that what is compared is what qtree's calls leave (its encoder threads joined)
    qtree.render(scene, plan, tmp_path / "first", width=160, height=120, fps=5)
    assert_unchanged(lambda: qtree.render(scene, plan, tmp_path / "render", width=160, height=120, fps=5), capfd)
    assert (tmp_path / "render" / "plan.json").exists()
    assert_unchanged(lambda: qtree.run(scene, tmp_path / "run"), capfd)
    assert (tmp_path / "run" / "plan.json").exists()


def test_a_python_oracle_that_raises_leaves_the_process_as_it_found_it(capfd):
    def ask(obj, prefix):
        raise RuntimeError("the user's oracle failed")

    raised = []

    def call():
        try:
            qtree.plan(qtree.Oracle(ask, ["A", "B"], "T"), policy="search")
        except RuntimeError as e:
            raised.append(str(e))

    assert_unchanged(call, capfd)
    assert raised and "the user's oracle failed" in raised[0]


def test_a_call_interrupted_by_ctrl_c_leaves_the_process_as_it_found_it(capfd):
    import time

    def ask(obj, prefix):
        time.sleep(0.02)
        return len(prefix) >= 3 or obj != "T"

    interrupted = []

    def call():
        timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
        timer.start()
        try:
            qtree.analyze(qtree.Oracle(ask, [f"O{k}" for k in range(8)], "T"))
        except KeyboardInterrupt:
            interrupted.append(True)
        timer.join()

    assert_unchanged(call, capfd)
    assert interrupted == [True]


def test_the_time_limit_of_one_call_does_not_reach_the_next(capfd):
    import time

    def slow(obj, prefix):
        time.sleep(0.05)
        return obj != "T" or len(prefix) >= 2

    oracle = qtree.Oracle(slow, ["A", "B", "C"], "T")
    r = qtree.plan(oracle, policy="heg", time_limit=0.2)
    assert r.stopped.startswith("the time limit")
    time.sleep(0.3)  # past the first call's deadline: the next call has none
    # a call that sets no limits of its own (a relocation's check points) meets none
    assert qtree.Scene.load(FREE).relocate("B", no_physics=True).feasible
    again = qtree.plan(qtree.load_synthetic(PAPER_N5), policy="heg")
    assert again.to_dict().get("stopped") is None and again.optimal


def test_the_users_memory_is_not_capped_by_a_call():
    """The issue's snippet: the user's own 2.6 GB, a plan, then 1 GB more."""
    script = textwrap.dedent(f"""
        import resource, numpy as np, qtree
        a = np.ones(int(2.6e9) // 8)
        before = resource.getrlimit(resource.RLIMIT_DATA)
        r = qtree.plan(qtree.load_synthetic({PAPER_N5!r}))
        assert r.optimal, r
        assert resource.getrlimit(resource.RLIMIT_DATA) == before, resource.getrlimit(resource.RLIMIT_DATA)
        b = np.ones(int(1e9) // 8)
        print("allocated", a.nbytes + b.nbytes)
    """)
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert "allocated 3600000000" in out.stdout


def test_a_call_over_its_memory_budget_stops_with_the_budget_message_and_leaves_memory_to_the_host():
    """RND on a 40-object problem grows a tree of a hundred thousand nodes past a 100 MB budget:
    the call stops with its partial result, flagged, and the process can still allocate."""
    script = textwrap.dedent(f"""
        import resource, numpy as np, qtree
        before = resource.getrlimit(resource.RLIMIT_DATA)
        r = qtree.plan(qtree.load_synthetic({GEN_N40!r}), policy="rnd", max_episodes=200000, memory_limit=100)
        print("stopped:", r.stopped, r.episodes < 200000)
        assert resource.getrlimit(resource.RLIMIT_DATA) == before
        b = np.ones(int(1e9) // 8)
        print("allocated", b.nbytes)
    """)
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    assert "stopped: the memory budget of 100 MB was reached True" in out.stdout
    assert "allocated 1000000000" in out.stdout


def test_the_main_jobs_drawing_thread_leaves_no_low_priority_threads_in_the_host(tmp_path):
    """The main job draws on a thread at a lower priority while physics verifies the plan; the GL
    driver's threads, which it keeps for the process's life, start on the caller's thread all the
    same: after a first run, the host's threads have the priorities they have after a first render."""
    def nices_after(call):
        script = textwrap.dedent(f"""
            import os, qtree
            scene = qtree.Scene.load({FREE!r})
            {call}
            nices = []
            for t in os.listdir("/proc/self/task"):
                with open(f"/proc/self/task/{{t}}/stat") as f:
                    nices.append(int(f.read().rsplit(")", 1)[1].split()[16]))
            print(sorted(nices))
        """)
        out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
        assert out.returncode == 0, out.stderr
        return out.stdout.strip()

    drawn = nices_after(f"qtree.render(scene, qtree.plan(scene), {str(tmp_path / 'r')!r}, width=160, height=120, fps=5)")
    ran = nices_after(f"qtree.run(scene, {str(tmp_path / 'run')!r})")
    assert ran == drawn
    if os.nice(0) == 0:  # the drawing thread's nice 10 left on none (a test run itself niced has them all there)
        assert "10" not in ran.strip("[]").split(", ")
