"""foid.Client against a real foidd on a private loopback domain: submit, wait with progress,
the result equal to `foid run`'s, list and query, cancel, threads, and the errors."""

import threading

import numpy
import pytest

import foid
from conftest import (DOMAIN, claim_loopback_domain, example, foid_run_json, small_experiment,
                      without_times)


def test_health_answers(daemon):
    health = daemon.client.health()
    assert isinstance(health, dict) and health


def test_submit_wait_with_progress_gives_foid_runs_result(daemon, tmp_path):
    spec = small_experiment(runs=3, method="cvode")
    job = daemon.client.submit(spec)
    assert isinstance(job, str) and job
    seen = []
    result = daemon.client.wait(job, progress=lambda fraction, state, message: seen.append((fraction, state)))
    assert seen and seen[-1][1] == "done" and seen[-1][0] == pytest.approx(1.0)
    assert all(0.0 <= fraction <= 1.0 for fraction, _ in seen)
    assert result["job"] == job and result["daemon"]
    assert isinstance(result["result"]["monte_carlo"]["table"][0]["estimates"], numpy.ndarray)
    assert without_times(result) == without_times(foid_run_json(spec, tmp_path))
    assert without_times(daemon.client.result(job)) == without_times(result)
    assert without_times(foid.run(spec)) == without_times(result)


def test_identify_data_go_as_arrays(daemon, tmp_path):
    simulated = foid.run(example("simulate_alpha_0.9.json"))["result"]["simulation"]
    spec = example("identify_alpha_0.9.json")
    del spec["data"]
    job = daemon.client.submit(spec, u=simulated["u"], y=simulated["y"])
    served = daemon.client.wait(job)
    assert without_times(served) == without_times(foid.run(spec, u=simulated["u"], y=simulated["y"]))


def test_list_and_query_find_the_job(daemon):
    job = daemon.client.submit(example("design_alpha_1.0.json"))
    daemon.client.wait(job)
    listed = daemon.client.list(kind="design", limit=50)
    assert job in [row["job"] for row in listed["jobs"]]
    found = daemon.client.query("kind=design", status="done", include_results=True)
    rows = {row["job"]: row for row in found["jobs"]}
    assert job in rows and isinstance(rows[job]["result"]["spectrum"]["c"], numpy.ndarray)
    assert daemon.client.status(job)["state"] == "done"


class StopWaiting(Exception):
    """Raised by a progress callback: the wait ends there, the job goes on."""


def test_cancel_ends_a_running_job(daemon):
    spec = small_experiment(runs=2000, method="cvode")  # minutes unless cancelled
    job = daemon.client.submit(spec)

    def stop_once_running(fraction, state, message):
        if state == "running":
            raise StopWaiting()

    with pytest.raises(StopWaiting):
        daemon.client.wait(job, progress=stop_once_running)
    with pytest.raises(foid.NotFinished) as unfinished:
        daemon.client.result(job)
    assert unfinished.value.exit_code == 6
    with pytest.raises(foid.NotFinished):
        daemon.client.wait(job, max_wait=0.01)
    assert daemon.client.cancel(job)["cancelled"] is True
    with pytest.raises(foid.JobFailed) as failed:
        daemon.client.wait(job)
    assert failed.value.status == "cancelled"
    assert daemon.client.cancel(job)["cancelled"] is False  # it had already ended


def test_two_threads_submit_at_once_on_one_client(daemon):
    spec = example("design_alpha_1.0.json")
    results, errors = [None, None], []
    barrier = threading.Barrier(2)

    def submit_and_wait(slot):
        try:
            barrier.wait()
            results[slot] = daemon.client.wait(daemon.client.submit(spec))
        except Exception as error:  # reported below, in the test's thread
            errors.append(error)

    threads = [threading.Thread(target=submit_and_wait, args=(slot,)) for slot in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors
    assert results[0]["job"] != results[1]["job"]
    assert without_times(results[0]) == without_times(results[1])


def test_an_unknown_job_is_not_found(daemon):
    with pytest.raises(foid.NotFound):
        daemon.client.result("00000000-0000-4000-8000-000000000000")


def test_a_spec_foidd_refuses_is_a_spec_error(daemon):
    with pytest.raises(foid.SpecError) as raised:
        daemon.client.submit({"kind": "simulate", "plant": {"gain": 1, "time_constant": 1, "alpha": "x"}})
    assert raised.value.field == "plant.alpha"


def test_no_daemon_on_an_empty_domain():
    client = foid.Client(domain=claim_loopback_domain(), timeout=0.5)
    with pytest.raises(foid.NoDaemon) as raised:
        client.health()
    assert raised.value.exit_code == 5
    assert isinstance(raised.value, ConnectionError)


def test_a_closed_client_refuses_calls():
    client = foid.Client(domain=DOMAIN, timeout=0.5)
    with client:
        pass
    with pytest.raises(foid.FoidError):
        client.health()


def test_a_domain_out_of_range_is_a_spec_error():
    with pytest.raises(foid.SpecError) as raised:
        foid.Client(domain=233)
    assert raised.value.field == "domain"
