#!/usr/bin/env python3
"""Campaigns (kind "campaign") against one-shot designs, by Monte-Carlo, with `foid run`.

For each plant (k = 1, T = 1 s; α = 0.8, and the paper's α = 1.1) and a wrong prior guess
(α = 1, T 30 % high), R repetitions (seed i for the noise and the signal) of
  - the campaign from the guess (examples/campaign.json: least-costly rounds of N = 500,
    at most 6 rounds, stop when the requirement holds at the estimate);
  - the one-shot least-costly design at the guess: the campaign's round 1 alone;
  - the oracle: the one-shot design at the true plant (round 1 with the guess = the plant).
Each is judged twice: by its own check (ε_SI ⊂ Θapp at the estimate, with the estimate's
covariance — what a user without the plant sees) and against the truth, by the relative
frequency error of the final OE estimate, Vapp(θ̂) = (1/2π) ∫ |G(θ̂) − G0|² / |G0|² dω ≤ 1/γ
(G0 the plant's model at model_ora; the plant is simulated at model_ora, the paper's tables'
setting, so that the OE structure has no bias floor).

Usage: bench/campaign_monte_carlo.py BUILD/client/foid [--repetitions R]
Prints a Markdown table (docs/methods.md "Campaigns").
"""
import argparse
import cmath
import json
import math
import os
import statistics
import subprocess
import tempfile

EXAMPLES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples")
GUESS = {"gain": 1.0, "time_constant": 1.3, "alpha": 1.0}
GRID = 4096  # midpoint rule on (0, π): the integrand is smooth, 4096 points are ample


def run(foid, spec):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as file:
        json.dump(spec, file)
    try:
        out = subprocess.run([foid, "run", "--json", file.name], capture_output=True, text=True)
    finally:
        os.unlink(file.name)
    return json.loads(out.stdout)


def response(model, omega):
    z = cmath.exp(-1j * omega)
    numerator = sum(b * z ** (model["nk"] + i) for i, b in enumerate(model["b"]))
    denominator = sum(f * z ** i for i, f in enumerate(model["f"]))
    return numerator / denominator


def relative_frequency_error(estimate, truth):
    total = 0.0
    for k in range(GRID):
        omega = (k + 0.5) * math.pi / GRID
        g0 = response(truth, omega)
        total += abs(response(estimate, omega) - g0) ** 2 / abs(g0) ** 2
    return total / GRID  # (1/2π) ∫_{−π}^{π} = (1/π) ∫_0^π for real coefficients


def spec_for(alpha, seed, rounds, guess):
    with open(os.path.join(EXAMPLES, "campaign.json")) as file:
        spec = json.load(file)
    spec["plant"]["alpha"] = alpha
    spec["campaign"].update({"rounds": rounds, "seed": seed, "guess": guess})
    spec["design"]["signal_seed"] = seed
    return spec


def summarize(foid, alpha, rounds, guess, repetitions):
    met, truly, used, energy = 0, 0, [], []
    for seed in range(1, repetitions + 1):
        out = run(foid, spec_for(alpha, seed, rounds, guess))
        if out["status"] != "done":
            used.append(rounds)
            continue
        result = out["result"]
        totals = result["totals"]
        met += totals["satisfied"]
        gamma = result["setup"].get("gamma", 100.0)
        truly += relative_frequency_error(result["rounds"][-1]["oe"], result["model"]) <= 1.0 / gamma
        used.append(totals["rounds"])
        energy.append(totals["energy"])
    return {
        "met": met / repetitions,
        "truly": truly / repetitions,
        "rounds": statistics.mean(used),
        "max_rounds": max(used),
        "energy": statistics.median(energy) if energy else float("nan"),
        "failed": repetitions - len(energy),
    }


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("foid")
    parser.add_argument("--repetitions", type=int, default=100)
    arguments = parser.parse_args()
    print("| plant α | design | requirement met (own check) | Vapp(θ̂) ≤ 1/γ (truth) | rounds (mean, max) | "
          "median energy ((input units)²·samples) | failed |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for alpha in (0.8, 1.1):
        truth = {"gain": 1.0, "time_constant": 1.0, "alpha": alpha}
        for name, rounds, guess in (("campaign from the guess", 6, GUESS),
                                    ("one-shot at the guess", 1, GUESS),
                                    ("one-shot at the plant (oracle)", 1, truth)):
            s = summarize(arguments.foid, alpha, rounds, guess, arguments.repetitions)
            print(f"| {alpha} | {name} | {100 * s['met']:.0f} % | {100 * s['truly']:.0f} % | "
                  f"{s['rounds']:.2f}, {s['max_rounds']} | {s['energy']:.4g} | {s['failed']} |")


if __name__ == "__main__":
    main()
