"""Fixtures of the Python package's tests: the built programs, a private loopback DDS domain,
a real foidd on it, and `foid run` to compare against. CTest sets the paths
(tests/CMakeLists.txt); PYTHONPATH points at the build tree's package."""

import copy
import fcntl
import json
import os
import signal
import subprocess
import tempfile
import time

import numpy
import pytest

import foid

FOID_CLI = os.environ["FOID_CLI"]
FOIDD = os.environ["FOIDD"]
FOID_WORKER = os.environ["FOID_WORKER"]
EXAMPLES = os.environ["FOID_EXAMPLES"]
HOSTILE = os.environ["FOID_HOSTILE"]
LOOPBACK_XML = os.environ["FOID_CYCLONEDDS_LOOPBACK_XML"]

_claims = []  # open lock files: a domain stays this process's until it exits


def claim_loopback_domain():
    """The first free test domain from 1 + pid % 230 on, held by a lock file, exactly as the
    C++ tests claim theirs (tests/proto/loopback_domain.h), so no two test processes meet."""
    first = os.getpid() % 230
    for i in range(230):
        domain = 1 + (first + i) % 230
        handle = open(f"/tmp/foid-test-domain-{domain}.lock", "a+")
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            handle.close()
            continue
        _claims.append(handle)
        return domain
    raise RuntimeError("all 230 test domains are taken")


# Before the first participant: Cyclone reads CYCLONEDDS_URI when it creates a domain.
os.environ["CYCLONEDDS_URI"] = "file://" + LOOPBACK_XML
DOMAIN = claim_loopback_domain()


def example(name):
    with open(os.path.join(EXAMPLES, name)) as file:
        return json.load(file)


def cli(*arguments, check=True):
    """`foid ARGUMENTS` on this test's domain; returns (exit code, stdout)."""
    run = subprocess.run([FOID_CLI, *arguments], capture_output=True, text=True,
                         env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})
    if check and run.returncode != 0:
        raise AssertionError(f"foid {' '.join(arguments)} exited {run.returncode}: {run.stderr}")
    return run.returncode, run.stdout


def foid_run_json(spec, folder):
    """`foid run SPEC --json` of a spec dict, written to a file as a user would."""
    path = os.path.join(folder, "spec.json")
    with open(path, "w") as file:
        json.dump(spec, file)
    code, out = cli("run", path, "--json", check=False)
    document = json.loads(out)
    assert code == (0 if document["status"] == "done" else 1)
    return document


def plain(value):
    """A result with its numpy arrays as lists: what json.loads gives for the same document."""
    if isinstance(value, numpy.ndarray):
        return value.tolist()
    if isinstance(value, dict):
        return {key: plain(member) for key, member in value.items()}
    if isinstance(value, list):
        return [plain(member) for member in value]
    return value


def without_times(result):
    """A result without what differs between two runs of one spec: the job id, the daemon,
    wall-clock timing and the SDP solver's own time (tests/server/daemon_harness.cc)."""
    result = copy.deepcopy(plain(result))
    for key in ("job", "daemon", "timing"):
        result.pop(key, None)

    def erase_seconds(solver):
        solver.pop("seconds", None)
        for attempt in solver.get("attempts", []):
            attempt.pop("seconds", None)

    body = result.get("result")
    if isinstance(body, dict):
        if "solver" in body:
            erase_seconds(body["solver"])
        monte_carlo = body.get("monte_carlo")
        if monte_carlo:
            for row in monte_carlo["table"]:
                erase_seconds(row["design"]["solver"])
            if "least_costly_design" in monte_carlo:
                erase_seconds(monte_carlo["least_costly_design"]["solver"])
    return result


def small_experiment(runs=3, method="exact"):
    """The paper's α = 0.9 experiment at a few runs and two power bounds: seconds, not minutes."""
    spec = example("paper_experiment_alpha_0.9.json")
    spec["experiment"] = {"runs": runs, "seed": 1, "power_bounds": [1, 1000]}
    spec["simulation"] = {"method": method}
    return spec


def wait_until(condition, timeout_s, what):
    """Polls `condition` until it holds (tests/support/wait_until.h): no fixed sleep decides."""
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError(f"{what}: not within {timeout_s} s")
        time.sleep(0.05)


class Daemon:
    """The real foidd on this process's domain, on a fresh SQLite file."""

    def __init__(self, folder):
        self.folder = folder
        self.log = open(os.path.join(folder, "foidd.log"), "w")
        self.process = subprocess.Popen(
            [FOIDD, "--db", os.path.join(folder, "jobs.sqlite"), "--domain", str(DOMAIN),
             "--workers", "2", "--worker-executable", FOID_WORKER],
            stdout=self.log, stderr=subprocess.STDOUT,
            env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})
        self.client = foid.Client(domain=DOMAIN, timeout=2.0)

        def healthy():
            assert self.process.poll() is None, "foidd exited at start-up: " + self.log_text()
            try:
                self.client.health()
                return True
            except foid.NoDaemon:
                return False

        wait_until(healthy, 30, "foidd answering health")

    def log_text(self):
        with open(self.log.name) as file:
            return file.read()

    def stop(self):
        self.client.close()
        self.process.send_signal(signal.SIGTERM)
        code = self.process.wait(timeout=30)
        self.log.close()
        return code


@pytest.fixture(scope="session")
def daemon():
    with tempfile.TemporaryDirectory(prefix="foid-python-daemon-") as folder:
        started = Daemon(folder)
        yield started
        assert started.stop() == 0, started.log_text()
