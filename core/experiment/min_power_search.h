#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/experiment/monte_carlo.h"

namespace foid {

/// How the Monte-Carlo minimum-power search runs (docs/reproduction.md, "minimum power by
/// Monte-Carlo").
struct MinPowerSearchOptions {
  double probability = 0.95;         ///< Required share p of estimates inside Θapp, in (0, 1).
  double relative_tolerance = 0.02;  ///< Relative resolution of the power found, > 0.
  int max_steps = 40;                ///< Most power levels the search may evaluate (each R runs).
};

/// One power level of the search: R runs at the spectrum scale·c*.
struct MinPowerStep {
  int grid_index = 0;        ///< k of scale = (1 + tolerance)^k.
  double scale = 1.0;        ///< s: the spectrum is s·c*, the input √s times the one at s = 1.
  double power = 0.0;        ///< s·P*, (input units)².
  int inside = 0;            ///< Runs whose estimate lies in Θapp.
  int failed_runs = 0;       ///< Simulation failures (counted as outside).
  double inside_fraction = 0.0;  ///< inside / R.
};

/// A two-sided binomial confidence interval for a share.
struct ShareInterval {
  double low = 0.0;
  double high = 1.0;
};

/// Wilson's score interval (Wilson 1927) for `successes` out of `trials` at two-sided
/// confidence `level`: centre (x + z²/2)/(n + z²), half-width z √(x(n−x)/n + z²/4)/(n + z²),
/// z the normal quantile of (1 + level)/2. trials ≥ 1, 0 ≤ successes ≤ trials, 0 < level < 1.
ShareInterval WilsonInterval(int successes, int trials, double level);

/// The outcome of SearchMinimumPower. `found` false: the search did not bracket the answer
/// within max_steps power levels (`message` says which way it was going).
struct MinPowerSearchResult {
  bool found = false;
  std::string message;
  double asymptotic_power = 0.0;   ///< P* = c*_0 of the spectrum searched along.
  double scale = 0.0;              ///< The least grid scale s with inside_fraction ≥ p.
  double monte_carlo_power = 0.0;  ///< s·P*, (input units)².
  double ratio = 0.0;              ///< monte_carlo_power / asymptotic_power = s.
  int answer_step = -1;            ///< Index in `steps` of the level at s.
  int below_step = -1;             ///< Index in `steps` of the level at s/(1 + tolerance).
  ShareInterval interval;          ///< 95 % Wilson interval of the fraction at s.
  std::vector<MinPowerStep> steps;  ///< Every level evaluated, in the order evaluated.
};

/// Least power at which the share of the R = `runs` Monte-Carlo estimates θ̂ inside the
/// application set, ½ (θ̂−θ0)ᵀ V''app (θ̂−θ0) ≤ 1/γ (setup.application_hessian, setup.gamma),
/// is at least options.probability, along the spectrum shape setup.spectrum (c*, normally the
/// least-costly design, whose power c*_0 is the asymptotic answer P*).
///
/// Levels lie on the grid s_k = (1 + tol)^k. Common random numbers: every level runs the
/// same run indices, so the same input and noise seeds (RunMonteCarloTrials with the spectrum
/// s_k·c*, whose realized input is √s_k times that at s = 1): the share is then (nearly)
/// monotone in s. The search evaluates k = 0, steps k by ±K (K = round(ln 2 / ln(1 + tol)),
/// about a doubling or halving) until the share crosses p, then bisects on k until two
/// neighbours k−1 (share < p) and k (share ≥ p) are both evaluated; the answer is s_k. A run
/// whose simulation fails counts as outside (the requirement asks for an estimate). Every
/// level is passed to `on_step` as it is done (progress). Deterministic for a given setup.
/// Throws InvalidArgument ("experiment.probability", "experiment.relative_tolerance",
/// "experiment.max_steps", "experiment.runs", "design.application") for bad arguments.
MinPowerSearchResult SearchMinimumPower(const MonteCarloSetup& setup, int runs,
                                        const MinPowerSearchOptions& options,
                                        const std::function<void(const MinPowerStep&)>& on_step = {});

}  // namespace foid
