"""The batched calls and the simulation release the GIL: a Python thread makes progress while
they run in the main thread. No timing threshold: with the interpreter's switch interval set
to 10 s, a thread that holds the GIL in C++ gives no other thread a turn until it returns, and
then the main thread reads the counter before any forced switch; so a count > 0 during the call
means the call released the GIL. The worker sleeps between increments (sleep releases the GIL)
so that the main thread gets it back at once when the call ends."""

import sys
import threading
import time

import numpy as np

import puma560


def progress_during(call):
    """How many times another Python thread incremented a counter while `call` ran."""
    started, done = threading.Event(), threading.Event()
    count = [0]

    def worker():
        started.wait()
        while not done.is_set():
            count[0] += 1
            time.sleep(0.0005)

    old = sys.getswitchinterval()
    sys.setswitchinterval(10.0)
    t = threading.Thread(target=worker)
    try:
        t.start()
        started.set()
        before = count[0]
        call()
        after = count[0]
    finally:
        done.set()
        t.join()
        sys.setswitchinterval(old)
    return after - before


def test_batched_ik_releases_the_gil(model):
    T = model.fk(np.random.default_rng(1).uniform(-1, 1, (20000, 6)))
    assert progress_during(lambda: model.ik(T)) > 0


def test_batched_dynamics_release_the_gil(model):
    Q = np.random.default_rng(2).uniform(-1, 1, (20000, 6))
    assert progress_during(lambda: model.inverse_dynamics(Q, Q, Q)) > 0


def test_simulation_releases_the_gil(source_dir):
    d = puma560.load_scenario(source_dir / "scenarios" / "planar_dnl_case1.json").to_dict()
    d["simulation"]["end_time_s"] = 0.1
    s = puma560.Scenario.from_dict(d)
    assert progress_during(lambda: puma560.simulate(s)) > 0


def test_batched_calls_in_threads_give_the_single_thread_results(model):
    Q = np.random.default_rng(3).uniform(-1, 1, (4, 2000, 6))
    expected = [model.jacobian(Q[k]) for k in range(4)]
    out = [None] * 4

    def work(k):
        out[k] = model.jacobian(Q[k])

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in range(4):
        np.testing.assert_array_equal(out[k], expected[k])


def test_the_check_fails_for_a_call_that_holds_the_gil():
    # sum() over a range runs in C with the GIL held: the other thread gets no turn.
    assert progress_during(lambda: sum(range(3_000_000))) == 0
