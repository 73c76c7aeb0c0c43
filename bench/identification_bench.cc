// Identification of 500 samples of the paper's three discretized models: the two
// iterative cases (LM) and the linear one (fixed F, least squares). The data are
// generated once per benchmark; only IdentifyOutputError is timed.
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/identification/oe_identification.h"
#include "core/simulation/white_noise.h"

namespace foid {
namespace {

constexpr std::size_t kSamples = 500;
constexpr double kNoiseVariance = 0.1;

struct Case {
  DiscreteOeModel truth;
  std::vector<int> free;
  std::vector<double> start_factors;  // start θ = θ0 ⊙ factors
};

void Identify(benchmark::State& state, const Case& setup) {
  const std::vector<double> input = WhiteGaussianNoise(kSamples, 1.0, 1);
  std::vector<double> output = setup.truth.Filter(input);
  const std::vector<double> noise = WhiteGaussianNoise(kSamples, kNoiseVariance, 2);
  for (std::size_t t = 0; t < kSamples; ++t) output[t] += noise[t];
  std::vector<double> theta = setup.truth.Theta();
  for (std::size_t i = 0; i < theta.size(); ++i) theta[i] *= setup.start_factors[i];
  const DiscreteOeModel start = setup.truth.WithTheta(theta);

  int iterations = 0;
  for (auto _ : state) {
    const OeEstimate estimate = IdentifyOutputError(input, output, start, setup.free);
    benchmark::DoNotOptimize(estimate.theta.data());
    iterations = estimate.iterations;
  }
  state.counters["lm_iterations"] = iterations;
}

void BM_AlphaOneLevenbergMarquardt(benchmark::State& state) {
  Identify(state, {{{0.0487}, {1.0, -0.9512}, 1, 0.05}, {0, 1}, {1.1, 0.98}});
}
void BM_AlphaZeroPointNineLeastSquares(benchmark::State& state) {
  Identify(state, {{{0.0156, 0.0379}, {1.0, -0.9397}, 0, 0.05}, {0, 1}, {1.0, 1.0, 1.0}});
}
void BM_AlphaOnePointOneLevenbergMarquardt(benchmark::State& state) {
  Identify(state,
           {{{0.0327, -0.0262}, {1.0, -1.86, 0.8663}, 1, 0.05}, {0, 1, 2, 3}, {1.05, 0.95, 0.95, 1.05}});
}

BENCHMARK(BM_AlphaOneLevenbergMarquardt)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AlphaZeroPointNineLeastSquares)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AlphaOnePointOneLevenbergMarquardt)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace foid
