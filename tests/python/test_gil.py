"""The GIL is released while a job's blocks run: another Python thread runs meanwhile."""

import sys
import threading
import time

import foid
from conftest import small_experiment


def test_another_thread_runs_python_while_a_job_computes():
    # With a switch interval far longer than the job, Python never takes the GIL from a thread
    # that holds it: the counting thread below can run only where foid.run lets the GIL go.
    # Were it held through the blocks, the count would not move between the first progress
    # call and the last.
    spec = small_experiment(runs=8, method="cvode")  # one block per Monte-Carlo run
    counted = [0]
    seen_at_progress = []
    previous_interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        job = threading.Thread(
            target=lambda: foid.run(spec, progress=lambda _: seen_at_progress.append(counted[0])))
        job.start()
        while job.is_alive():
            counted[0] += 1
            time.sleep(0)  # lets the job's thread take the GIL back after a block
        job.join()
    finally:
        sys.setswitchinterval(previous_interval)
    assert len(seen_at_progress) >= 3
    assert seen_at_progress[-1] > seen_at_progress[0]
