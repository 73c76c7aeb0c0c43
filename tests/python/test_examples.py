"""examples/python: Table 1 in-process and through a real foidd with its MAPE figure, and
k, T, α from a CSV, run as a user runs them (at a few Monte-Carlo runs, to stay fast)."""

import os
import re
import subprocess
import sys

from conftest import DOMAIN

EXAMPLES_PYTHON = os.path.join(os.environ["FOID_EXAMPLES"], "python")


def run_example(name, *arguments, cwd):
    run = subprocess.run([sys.executable, os.path.join(EXAMPLES_PYTHON, name), *arguments],
                         capture_output=True, text=True, cwd=cwd, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    return run.stdout


def test_table1_in_process_and_through_foidd(daemon, tmp_path):
    figure = tmp_path / "mape.png"
    out = run_example("table1.py", "--runs", "3", "--out", str(figure), "--domain", str(DOMAIN), cwd=tmp_path)
    assert "in-process (3 runs per δ" in out and "through foidd" in out
    assert "the same MAPE to the last bit" in out
    assert len(re.findall(r"^\s+(1|170|1000)\s+\d", out, re.MULTILINE)) == 6  # 3 rows, twice
    with open(figure, "rb") as file:
        assert file.read(8) == b"\x89PNG\r\n\x1a\n"


def test_identify_csv_recovers_alpha(tmp_path):
    out = run_example("identify_csv.py", "--demo", cwd=tmp_path)
    assert (tmp_path / "identify_demo.csv").is_file()
    fits = {name: [float(number) for number in numbers]
            for name, *numbers in re.findall(r"^\s+(\w+) = ([-0-9.]+) ± ([0-9.]+)(?: s)?\s+\(ORA bias ([-+0-9.]+)\)",
                                             out, re.MULTILINE)}
    assert set(fits) == {"gain", "time_constant", "alpha"}, out
    # The demo plant is 1 / (s^0.9 + 1) (20 pairs): each estimate lies within its ORA bias
    # (the 9-pair model's own error) and 4 standard deviations (the noise's) of the truth.
    for name, (estimate, deviation, bias) in fits.items():
        truth = 0.9 if name == "alpha" else 1.0
        assert abs(estimate - truth) <= abs(bias) + 4 * deviation, (name, estimate, deviation, bias)
