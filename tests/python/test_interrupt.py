"""The GIL is released while the core works, and Ctrl-C (SIGINT) reaches the
core's cancel: KeyboardInterrupt comes within a fraction of the work's time."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import rotavg


def big_set(n, seed=2):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4)) * 0.05 + [1.0, 0.0, 0.0, 0.0]
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def test_other_threads_run_during_a_call():
    q = big_set(400_000)
    ticks = 0
    stop = threading.Event()

    def count():
        nonlocal ticks
        while not stop.is_set():
            ticks += 1

    t = threading.Thread(target=count)
    t.start()
    time.sleep(0.01)
    start = ticks
    rotavg.average(q, methods="ri-rv,ri-l1,ri-m")
    during = ticks - start
    stop.set()
    t.join()
    assert during > 1000  # a held GIL would let it run only at the switch interval


def test_ctrl_c_cancels_the_core():
    # 10^5 bootstrap replicates of 2 x 10^5 samples take minutes: only a cancel
    # that reaches the core ends the call within seconds of the signal.
    q = big_set(200_000)
    timer = threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        rotavg.average(q, methods="ri-rv", confidence=0.95, bootstrap=100_000)
    took = time.monotonic() - start
    timer.join()
    assert took < 3.0, took
    # The module works on after an interrupt.
    assert rotavg.average(q[:10], methods="eu-svd")["eu-svd"].status == "ok"
