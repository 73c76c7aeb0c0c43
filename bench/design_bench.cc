// Input-design solve time and iterations against the FIR length m, on the paper's α = 1 A-optimal
// problem (δ = 1, two free parameters; E-optimal at m = 20 and 80), for both backends, through
// DesignInput's default path (the recovery ladder's first step: docs/design.md §1, "Design"); a
// design the recovery ladder rescues (DSDP's first attempt ends in a numerical error, CSDP solves
// it); and a 100-run Monte-Carlo experiment.
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/model/continuous_model.h"
#include "core/design/input_design.h"
#include "core/job/job_runner.h"
#include "core/sdp/csdp_solver.h"
#include "core/sdp/dsdp_solver.h"
#include "core/model/zero_order_hold.h"

namespace {

foid::FisherInformationBasis PaperBasis(int fir_length) {
  const foid::DiscreteOeModel model = foid::OeModelFromStateSpace(foid::DiscretizeZeroOrderHold(
      foid::ApproximateFractionalPlant(foid::FractionalInertialPlant(1, 1, 1.0), {}).state_space,
      0.05));
  return foid::ComputeFisherInformationBasis(model, {0, 1}, 0.1, fir_length);
}

void Design(benchmark::State& state, bool csdp,
            foid::DesignObjective objective = foid::DesignObjective::kAOptimal) {
  const foid::FisherInformationBasis basis = PaperBasis(static_cast<int>(state.range(0)));
  foid::InputDesignProblem problem;
  problem.objective = objective;
  problem.power_bound = 1.0;
  const foid::DesignSolverOptions options{csdp ? foid::SdpBackend::kCsdp : foid::SdpBackend::kDsdp,
                                          true};
  int iterations = 0;
  for (auto _ : state) {
    const foid::InputDesign design = foid::DesignInput(basis, problem, options);
    iterations = design.iterations;
    if (design.status != foid::SdpStatus::kOptimal) state.SkipWithError("not optimal");
  }
  state.counters["iterations"] = iterations;
}

void BM_DesignDsdp(benchmark::State& state) { Design(state, false); }
void BM_DesignCsdp(benchmark::State& state) { Design(state, true); }
BENCHMARK(BM_DesignDsdp)->ArgName("m")->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DesignCsdp)->ArgName("m")->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMillisecond);
// The same problem E-optimal (λ_min has a formulation of its own, rescaled apart from A's).
void BM_DesignEDsdp(benchmark::State& state) {
  Design(state, false, foid::DesignObjective::kEOptimal);
}
void BM_DesignECsdp(benchmark::State& state) {
  Design(state, true, foid::DesignObjective::kEOptimal);
}
BENCHMARK(BM_DesignEDsdp)->ArgName("m")->Arg(20)->Arg(80)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DesignECsdp)->ArgName("m")->Arg(20)->Arg(80)->Unit(benchmark::kMillisecond);

// The recovery path: the paper's α = 0.9 model (numerator free), A-optimal at m = 40 with
// the application set constrained, δ = 287.15 (a point of the design sweep's 200-bound grid,
// 8 % above P* = 266.05): DSDP's first attempt ends in a numerical error, CSDP (the ladder's
// second step) solves it. Its counter `attempts` says 2 while this still measures a recovery.
void BM_DesignRecovery(benchmark::State& state) {
  const foid::DiscreteOeModel model = foid::OeModelFromStateSpace(foid::DiscretizeZeroOrderHold(
      foid::ApproximateFractionalPlant(foid::FractionalInertialPlant(1, 1, 0.9), {}).state_space,
      0.05));
  std::vector<int> numerator;
  for (int i = 0; i < model.numerator_terms(); ++i) numerator.push_back(i);
  const foid::FisherInformationBasis basis = foid::ComputeFisherInformationBasis(model, numerator, 0.1, 40);
  foid::InputDesignProblem problem;
  problem.objective = foid::DesignObjective::kAOptimal;
  problem.power_bound = 0.1 * std::pow(2e4, 160 / 199.0);  // 287.15
  problem.application = foid::ApplicationRequirement{
      100.0, 0.95,
      foid::ApplicationHessian(model, numerator, foid::ApplicationCriterion::kRelativeFrequencyError)};
  std::size_t attempts = 0;
  for (auto _ : state) {
    const foid::InputDesign design = foid::DesignInput(basis, problem);
    attempts = design.attempts.size();
    if (design.status != foid::SdpStatus::kOptimal) state.SkipWithError("not optimal");
  }
  state.counters["attempts"] = static_cast<double>(attempts);
}
BENCHMARK(BM_DesignRecovery)->Unit(benchmark::kMillisecond);

void BM_Experiment100Runs(benchmark::State& state) {
  const nlohmann::json spec = {
      {"kind", "experiment"},
      {"plant", {{"alpha", 0.9}}},
      {"noise_variance", 0.1},
      {"model", {{"free", "numerator"}}},
      {"design", {{"objective", "A"}, {"power_bound", 170.0}}},
      {"simulation", {{"method", state.range(0) == 0 ? "cvode" : "exact"}}},
      {"experiment", {{"runs", 100}}}};
  const foid::JobSpec job = foid::ParseJobSpec(spec);
  for (auto _ : state) benchmark::DoNotOptimize(foid::RunJobJson(job));
}
BENCHMARK(BM_Experiment100Runs)->ArgName("exact")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
