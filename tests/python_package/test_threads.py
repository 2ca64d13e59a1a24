"""Long calls release the GIL, and Ctrl-C stops a simulation."""

import os
import signal
import threading
import time

import pytest

import bearing_fmu as bf


def test_a_simulation_lets_other_python_threads_run():
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    th = threading.Thread(target=ticker)
    th.start()
    t0 = time.perf_counter()
    bf.simulate(duration=20.0)  # about half a second
    elapsed = time.perf_counter() - t0
    stop.set()
    th.join()
    during = [t for t in ticks if t0 < t < t0 + elapsed]
    # holding the GIL for the whole run would leave the ticker at a handful of ticks (Python's
    # switch interval is 5 ms, and a call that holds the GIL is not preempted): a ticker that
    # ran through it ticks every ~1 ms
    assert elapsed > 0.1 and len(during) > 0.25 * elapsed / 0.001, (elapsed, len(during))


def test_ctrl_c_stops_a_long_simulation():
    # SIGINT to this process 0.3 s into a run that would take far longer (200 s simulated)
    timer = threading.Timer(0.3, os.kill, args=(os.getpid(), signal.SIGINT))
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        bf.simulate(duration=200.0)
    timer.join()
    # checked every 8192 samples (a few hundredths of a second at the CLI's speed)
    assert time.perf_counter() - t0 < 5.0
