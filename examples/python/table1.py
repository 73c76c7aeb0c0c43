#!/usr/bin/python3
"""The paper's Table 1 (α = 1.0, θ = [b0, f1], δ = 1, 170, 1000) from Python: in this process
with foid.run, then through a local foidd with foid.Client, and the MAPE figure (matplotlib).

    python3 examples/python/table1.py                    # 100 runs per δ, as the paper
    python3 examples/python/table1.py --runs 10 --out mape.png --in-process-only

The service part needs a foidd on the domain (README "A ten-minute tour": `foidd --db
tour.sqlite &` with CYCLONEDDS_URI=file://$PWD/examples/cyclonedds-local.xml).
"""

import argparse
import json
import os
import sys
import time

import matplotlib

matplotlib.use("Agg")  # to a file: no display needed
import matplotlib.pyplot as plt  # noqa: E402 (after the backend)
import numpy  # noqa: E402

import foid  # noqa: E402

EXAMPLES = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PARAMETERS = ["b0", "f1"]  # θ of eq. (31): 0.0488 q^-1 / (1 - 0.9512 q^-1)


def table_rows(result):
    """(δ, MAPE per parameter in %, share of runs inside Θapp) per power bound."""
    return [(row["power_bound"], row["mape"], row["inside_share"])
            for row in result["result"]["monte_carlo"]["table"]]


def print_table(title, result):
    print(f"{title} ({result['result']['monte_carlo']['runs']} runs per δ, "
          f"{result['timing']['seconds']:.2f} s)")
    print(f"  {'δ':>6}  {'MAPE b0':>9}  {'MAPE f1':>9}  {'inside Θapp':>11}")
    for power, mape, inside in table_rows(result):
        print(f"  {power:>6g}  {mape[0]:>8.3f} %  {mape[1]:>8.3f} %  {100 * inside:>9.1f} %")


def draw_mape(result, path):
    rows = table_rows(result)
    powers = numpy.array([power for power, _, _ in rows])
    mape = numpy.array([row_mape for _, row_mape, _ in rows])  # bounds × parameters
    figure, axes = plt.subplots(figsize=(5, 3.5))
    for index, name in enumerate(PARAMETERS):
        axes.loglog(powers, mape[:, index], "o-", label=name)
    axes.set_xlabel("power bound δ (input units)²")
    axes.set_ylabel("MAPE (%)")
    axes.set_title("Table 1: α = 1.0, A-optimal input")
    axes.grid(True, which="both", alpha=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, help="Monte-Carlo runs per δ (default: the spec's 100)")
    parser.add_argument("--out", default="mape_table1.png", help="the figure's file (PNG, SVG, PDF)")
    parser.add_argument("--domain", type=int, help="foidd's DDS domain (default: CYCLONEDDS_URI's)")
    parser.add_argument("--in-process-only", action="store_true", help="skip foidd")
    arguments = parser.parse_args()

    with open(os.path.join(EXAMPLES, "paper_experiment_alpha_1.0.json")) as file:
        spec = json.load(file)
    if arguments.runs:
        spec["experiment"]["runs"] = arguments.runs

    local = foid.run(spec)
    print_table("in-process", local)
    draw_mape(local, arguments.out)
    print(f"MAPE figure: {arguments.out}")
    if arguments.in_process_only:
        return 0

    try:
        with foid.Client(domain=arguments.domain) as client:
            started = time.monotonic()
            job = client.submit(spec)
            served = client.wait(job, progress=lambda fraction, state, message: print(
                f"\r  job {job}: {state} {100 * fraction:5.1f} %", end="", file=sys.stderr))
            print(file=sys.stderr)
    except foid.NoDaemon as error:
        print(f"no foidd: {error.rule}", file=sys.stderr)
        return 5
    print_table(f"through foidd (job {job}, {time.monotonic() - started:.2f} s from submit to result)",
                served)
    same = all(numpy.array_equal(a[1], b[1]) for a, b in zip(table_rows(local), table_rows(served)))
    print("the same MAPE to the last bit" if same else "the MAPE differ!")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
