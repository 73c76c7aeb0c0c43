"""Ctrl-C during a long in-process job: KeyboardInterrupt between two blocks of Monte-Carlo
runs, and foid stays usable after it."""

import os
import signal
import threading

import pytest

import foid
from conftest import example, small_experiment


def test_sigint_interrupts_a_long_experiment():
    spec = small_experiment(runs=5000, method="cvode")  # minutes if it ran to the end
    first_block = threading.Event()

    def interrupt_when_running():
        first_block.wait()
        os.kill(os.getpid(), signal.SIGINT)  # as Ctrl-C: Python raises in the main thread

    timer = threading.Thread(target=interrupt_when_running)
    timer.start()
    blocks = []

    def on_progress(fraction):
        blocks.append(fraction)
        first_block.set()

    with pytest.raises(KeyboardInterrupt):
        foid.run(spec, progress=on_progress)
    timer.join()
    assert 0 < blocks[-1] < 0.5  # stopped early: a block or a few after the signal
    assert foid.run(example("design_alpha_1.0.json"))["status"] == "done"
