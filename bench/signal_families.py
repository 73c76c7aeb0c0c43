#!/usr/bin/env python3
"""The signal families on the paper's designs, measured with `foid run`.

1. The nine A-optimal designs (α = 1.0, 0.9, 1.1; δ = 1, 170, 1000), each realized as a
   gaussian, a multisine and a binary signal at the design's power: crest factor and the
   share of the designed information kept (the smallest generalized eigenvalue of the
   realized Fisher information against the designed one).
2. The paper's three experiments under one amplitude bound |u − u0| ≤ U: each family at
   the largest power it fits (gaussian: its realization scaled to touch the bound), 100
   Monte-Carlo runs: power, crest factor, information kept, MAPE, share inside Θapp.

Usage: bench/signal_families.py BUILD/client/foid [--amplitude U] [--runs R]
Prints two Markdown tables (docs/methods.md "Signals a rig can play").
"""
import argparse
import json
import os
import subprocess
import tempfile

EXAMPLES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples")
FAMILIES = ["gaussian", "multisine", "binary"]
ALPHAS = ["1.0", "0.9", "1.1"]


def run(foid, spec):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as file:
        json.dump(spec, file)
    try:
        out = subprocess.run([foid, "run", "--json", file.name], capture_output=True, text=True, check=True)
    finally:
        os.unlink(file.name)
    return json.loads(out.stdout)


def paper_spec(alpha):
    with open(os.path.join(EXAMPLES, f"paper_experiment_alpha_{alpha}.json")) as file:
        return json.load(file)


def nine_designs(foid):
    print("| α | δ | " + " | ".join(f"{f} crest | {f} kept" for f in FAMILIES) + " |")
    print("|---" * (2 + 2 * len(FAMILIES)) + "|")
    for alpha in ALPHAS:
        for delta in [1, 170, 1000]:
            cells = [alpha, str(delta)]
            for family in FAMILIES:
                spec = paper_spec(alpha)
                spec["kind"] = "design"
                for key in ["simulation", "experiment"]:
                    spec.pop(key)
                spec["design"]["power_bound"] = delta
                spec["design"]["signal"] = {"type": family}
                signal = run(foid, spec)["result"]["signal"]
                cells += [f"{signal['crest_factor']:.3f}", f"{100 * signal['information']['kept']:.1f} %"]
            print("| " + " | ".join(cells) + " |")


def amplitude_table(foid, amplitude, runs):
    print(f"\n|α | family | power (input units)² | crest factor | information kept | MAPE θ1, θ2 (%) | inside Θapp |")
    print("|---|---|---|---|---|---|---|")
    for alpha in ALPHAS:
        for family in FAMILIES:
            spec = paper_spec(alpha)
            spec["experiment"] = {"runs": runs, "seed": 1}
            spec["design"]["signal"] = {"type": family, "amplitude_bound": amplitude}
            row = run(foid, spec)["result"]["monte_carlo"]["table"][0]
            signal = row["signal"]
            mape = ", ".join(f"{m:.3f}" for m in row["mape"])
            print(f"| {alpha} | {family} | {row['mean_sample_power']:.4g} | {signal['crest_factor']:.3f} | "
                  f"{100 * signal['information']['kept']:.1f} % | {mape} | {100 * row['inside_share']:.0f} % |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("foid")
    parser.add_argument("--amplitude", type=float, default=10.0)
    parser.add_argument("--runs", type=int, default=100)
    args = parser.parse_args()
    nine_designs(args.foid)
    amplitude_table(args.foid, args.amplitude, args.runs)


if __name__ == "__main__":
    main()
