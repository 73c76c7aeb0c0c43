// Realizing a designed spectrum as a signal a rig can play: each family at N = 10^3, 10^4 and
// 10^6 samples (one period of N; multisine and binary with their default 200 crest-factor and
// 200 projection steps), and a min-power design under an amplitude bound (the SDP, the
// family's signal, its realized Fisher information) against the same design without one.
//
// Medians: signal_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "core/job/job_runner.h"
#include "core/simulation/signal_family.h"

namespace foid {
namespace {

// The α = 0.9 A-optimal spectrum's shape: a low-pass FIR spectrum of m = 20 (h_t = 0.85^t).
std::vector<double> DesignedSpectrum() {
  std::vector<double> h(20);
  for (std::size_t t = 0; t < h.size(); ++t) h[t] = std::pow(0.85, static_cast<double>(t));
  std::vector<double> c(h.size(), 0.0);
  for (std::size_t k = 0; k < h.size(); ++k)
    for (std::size_t t = 0; t + k < h.size(); ++t) c[k] += h[t] * h[t + k];
  return c;
}

void BM_Realize(benchmark::State& state, SignalFamily family) {
  const std::vector<double> c = DesignedSpectrum();
  SignalOptions options;
  options.family = family;
  options.amplitude_bound = 1.0;
  const auto samples = static_cast<std::size_t>(state.range(0));
  double crest = 0.0;
  for (auto _ : state) {
    const RealizedSignal signal = RealizeSignal(c, samples, options);
    crest = signal.crest_factor;
    benchmark::DoNotOptimize(signal.deviation.data());
  }
  state.counters["crest_factor"] = crest;
}
BENCHMARK_CAPTURE(BM_Realize, gaussian, SignalFamily::kGaussian)
    ->Arg(1000)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Realize, multisine, SignalFamily::kMultisine)
    ->Arg(1000)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Realize, binary, SignalFamily::kBinary)
    ->Arg(1000)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMillisecond);

nlohmann::json MinPowerDesign(const nlohmann::json& signal) {
  nlohmann::json spec = {{"kind", "design"},
                         {"plant", {{"alpha", 0.9}}},
                         {"samples", 500},
                         {"noise_variance", 0.1},
                         {"model", {{"free", "numerator"}}},
                         {"design", {{"objective", "min-power"}, {"fir_length", 20},
                                     {"application", {{"gamma", 100}}}}}};
  if (!signal.is_null()) spec["design"]["signal"] = signal;
  return spec;
}

void BM_MinPowerDesign(benchmark::State& state, const nlohmann::json& signal) {
  const JobSpec spec = ParseJobSpec(MinPowerDesign(signal));
  for (auto _ : state) benchmark::DoNotOptimize(RunJobJson(spec));
}
BENCHMARK_CAPTURE(BM_MinPowerDesign, gaussian_unbounded, nlohmann::json())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MinPowerDesign, multisine_within_100,
                  nlohmann::json({{"type", "multisine"}, {"amplitude_bound", 100.0}}))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MinPowerDesign, binary_within_100,
                  nlohmann::json({{"type", "binary"}, {"amplitude_bound", 100.0}}))
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace foid
