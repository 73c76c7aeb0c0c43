#!/usr/bin/env python3
"""The Table 1 experiment as a straightforward numpy/scipy pipeline (bench/compare's peer).

Usage: table1_numpy.py FOID_RESULT.json [RUNS]
Reads what foid's `foid run --json` of the same spec printed: the discrete OE model
q^-nk B(q)/F(q) (the ZOH of the ORA plant, which the spec also simulates: plant_ora equals
model_ora), θ0, the free set (the numerator), N, λ0 and each power bound's designed FIR
spectrum c. Then, per power bound and run, the same steps as foid's Monte-Carlo run:
  1. the spectral factor h of Φu(z) = c_0 + Σ_k c_k (z^k + z^-k) (numpy.roots; the roots inside
     the unit circle, scaled so that Σ h_i² = c_0) — once per power bound, as foid does;
  2. u = h * e, e unit white noise (scipy.signal.lfilter, with m − 1 burn-in samples);
  3. y = B/F u (lfilter: the exact ZOH recursion) + white noise of variance λ0;
  4. the OE estimate: scipy.optimize.least_squares (Levenberg-Marquardt) on y − B(θ)/F u
     from θ0;
and prints one JSON line with the MAPE per free parameter and bound (to set beside foid's;
the random streams differ, so they agree only statistically) and the pipeline's own CPU time.
The designs are foid's: this side does not solve an SDP (foid's whole process does: it is
timed with its three designs). The process's whole time is measured from outside (run.sh).
"""
import json
import sys
import time

import numpy as np
from scipy.optimize import least_squares
from scipy.signal import lfilter


def spectral_factor(c):
    c = np.asarray(c, dtype=float)
    m = len(c)
    if m == 1:
        return np.array([np.sqrt(c[0])])
    # z^(m-1) Φu(z): coefficients c_{m-1} … c_1 c_0 c_1 … c_{m-1} (a palindrome).
    roots = np.roots(np.concatenate([c[:0:-1], c]))
    inside = roots[np.abs(roots) < 1.0]
    inside = inside[np.argsort(np.abs(inside))][: m - 1]  # zeros on the circle split evenly
    h = np.real(np.poly(inside))
    return h * np.sqrt(c[0] / np.dot(h, h))


def main():
    with open(sys.argv[1]) as stream:
        result = json.load(stream)["result"]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 100
    model, setup = result["model"], result["setup"]
    b, f, nk = np.array(model["b"]), np.array(model["f"]), model["nk"]
    theta0, free = np.array(model["theta0"]), model["free"]
    samples, noise_variance = setup["samples"], setup["noise_variance"]
    nb = len(b)
    numerator = lambda theta: np.concatenate([np.zeros(nk), theta[:nb]])
    denominator = lambda theta: np.concatenate([[1.0], theta[nb:]])
    rng = np.random.default_rng(1)
    cpu0 = time.process_time()
    table = []
    for row in result["monte_carlo"]["table"]:
        h = spectral_factor(row["design"]["spectrum"]["c"])
        m = len(h)
        estimates = []
        for _ in range(runs):
            u = lfilter(h, [1.0], rng.standard_normal(samples + m - 1))[m - 1:]
            y = lfilter(numerator(theta0), f, u) + np.sqrt(noise_variance) * rng.standard_normal(samples)

            def residual(free_theta):
                theta = theta0.copy()
                theta[free] = free_theta
                return y - lfilter(numerator(theta), denominator(theta), u)

            estimates.append(least_squares(residual, theta0[free], method="lm").x)
        estimates = np.array(estimates)
        mape = np.mean(np.abs(estimates - theta0[free]) / np.abs(theta0[free]), axis=0) * 100.0
        table.append({"power_bound": row["power_bound"], "mape": mape.tolist(),
                      "foid_mape": row["mape"]})
    print(json.dumps({"runs_per_bound": runs, "table": table,
                      "pipeline_cpu_s": time.process_time() - cpu0}))


if __name__ == "__main__":
    main()
