#!/usr/bin/python3
"""k, T and α of G(s) = k / (T s^α + 1) from a CSV of a measured input u and output y
(docs/methods.md "Identification beyond the paper"), with numpy reading the file.

    python3 examples/python/identify_csv.py DATA.csv --sampling-time 0.05
    python3 examples/python/identify_csv.py --demo      # simulates a 20-pair α = 0.9 plant first

The CSV has a header naming its columns u and y (and optionally t); the fit starts from
--gain, --time-constant and --alpha and models the plant with --pairs Oustaloup pairs.
"""

import argparse
import sys

import numpy

import foid


def read_csv(path):
    table = numpy.genfromtxt(path, delimiter=",", names=True)
    names = [name.lower() for name in table.dtype.names]
    if "u" not in names or "y" not in names:
        raise SystemExit(f"{path}: the header must name columns u and y (it has {', '.join(names)})")
    column = {name.lower(): name for name in table.dtype.names}
    return table[column["u"]], table[column["y"]]


def demo_csv(path, sampling_time):
    """A 20-pair (high-fidelity) simulation of 1 / (s^0.9 + 1) under white noise, written as CSV."""
    simulated = foid.run({
        "kind": "simulate", "plant": {"gain": 1.0, "time_constant": 1.0, "alpha": 0.9},
        "plant_ora": {"band": [0.001, 1000.0], "pairs": 20}, "sampling_time": sampling_time,
        "samples": 2000, "noise_variance": 0.01, "noise_seed": 7,
        "input": {"type": "white", "power": 100.0, "seed": 11}})["result"]["simulation"]
    numpy.savetxt(path, numpy.column_stack([simulated["u"], simulated["y"]]), delimiter=",",
                  header="u,y", comments="")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="?", help="the data: columns u, y (and t)")
    parser.add_argument("--demo", action="store_true", help="simulate demo data into identify_demo.csv")
    parser.add_argument("--sampling-time", type=float, default=0.05, help="Ts in seconds")
    parser.add_argument("--gain", type=float, default=0.5, help="k to start from")
    parser.add_argument("--time-constant", type=float, default=2.0, help="T to start from, in s")
    parser.add_argument("--alpha", type=float, default=0.6, help="α to start from")
    parser.add_argument("--pairs", type=int, default=9, help="Oustaloup pairs of the model")
    arguments = parser.parse_args()
    path = arguments.csv
    if arguments.demo:
        path = path or "identify_demo.csv"
        demo_csv(path, arguments.sampling_time)
    if not path:
        parser.error("give a CSV file, or --demo")

    u, y = read_csv(path)
    spec = {
        "kind": "identify",
        "plant": {"gain": arguments.gain, "time_constant": arguments.time_constant,
                  "alpha": arguments.alpha},
        "model_ora": {"band": [0.001, 1000.0], "pairs": arguments.pairs},
        "sampling_time": arguments.sampling_time,
        "identification": {"estimate": ["gain", "time_constant", "alpha"]},
    }
    try:
        result = foid.run(spec, u=u, y=y)
    except foid.SpecError as error:
        raise SystemExit(f"{path}: {error.field}: {error.rule}")
    fit = result["result"]["estimate"]["fractional"]
    print(f"{len(u)} samples of {path}, Ts = {arguments.sampling_time} s, {arguments.pairs} pairs: "
          f"{fit['status']} after {fit['iterations']} iterations")
    for name, unit in (("gain", ""), ("time_constant", " s"), ("alpha", "")):
        # ± one standard deviation; the ORA bias is how far the model's --pairs pairs alone
        # move the estimate (docs/methods.md).
        print(f"  {name:>13} = {fit[name]:.4f} ± {fit['standard_deviation'][name]:.4f}{unit}"
              f"  (ORA bias {fit['ora_bias'][name]:+.4f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
