#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/state_space.h"

namespace foid {

/// How the continuous plant is integrated between samples.
enum class SimulationMethod {
  kCvode = 0,           ///< SUNDIALS CVODE (BDF, dense direct solver), re-initialized per sample.
  kExactRecursion = 1,  ///< The exact ZOH recursion x(k+1) = Ad x(k) + Bd u(k): the fast path.
};

struct SimulationOptions {
  SimulationMethod method = SimulationMethod::kCvode;
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-12;
  long max_steps_per_sample = 100000;
};

struct SimulationDiagnostics {
  std::string solver;             ///< "cvode-bdf" or "exact-zoh".
  long internal_steps = 0;        ///< CVODE steps in all (0 for the recursion).
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  bool succeeded = true;          ///< False if CVODE failed; `message` says why.
  std::string message;
};

/// y(k·Ts) = G u + e for k = 0..N−1 with u held constant on [k·Ts, (k+1)·Ts).
struct SampledSimulation {
  std::vector<double> time_s;
  std::vector<double> input;
  std::vector<double> noiseless_output;
  std::vector<double> output;  ///< noiseless_output + white Gaussian noise
  SimulationDiagnostics diagnostics;
};

/// Simulates a continuous plant from rest under a zero-order-held input and samples its
/// output at t = k·Ts, then adds seeded white Gaussian noise of variance `noise_variance`
/// (WhiteGaussianNoise). Throws InvalidArgument on "sampling_time" (> 0), "noise_variance"
/// (≥ 0, finite), "input" (1..10^7 finite samples). An integrator failure is reported in
/// diagnostics, not thrown.
SampledSimulation SimulateSampled(const StateSpace& continuous_plant,
                                  const std::vector<double>& input, double sampling_period_s,
                                  double noise_variance, std::uint64_t noise_seed,
                                  const SimulationOptions& options = {});

}  // namespace foid
