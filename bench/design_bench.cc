// Input-design solve time and iterations against the FIR length m (issue 3), on the
// paper's α = 1 A-optimal problem (δ = 1, two free parameters), for both backends; and a
// 100-run Monte-Carlo experiment.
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

void Design(benchmark::State& state, bool csdp) {
  const foid::FisherInformationBasis basis = PaperBasis(static_cast<int>(state.range(0)));
  foid::InputDesignProblem problem;
  problem.objective = foid::DesignObjective::kAOptimal;
  problem.power_bound = 1.0;
  const auto solver = csdp ? foid::MakeCsdpSolver() : foid::MakeDsdpSolver();
  int iterations = 0;
  for (auto _ : state) {
    const foid::InputDesign design = foid::DesignInput(basis, problem, *solver);
    iterations = design.iterations;
    if (design.status != foid::SdpStatus::kOptimal) state.SkipWithError("not optimal");
  }
  state.counters["iterations"] = iterations;
}

void BM_DesignDsdp(benchmark::State& state) { Design(state, false); }
void BM_DesignCsdp(benchmark::State& state) { Design(state, true); }
BENCHMARK(BM_DesignDsdp)->ArgName("m")->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DesignCsdp)->ArgName("m")->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMillisecond);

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
  for (auto _ : state) benchmark::DoNotOptimize(foid::RunJob(job));
}
BENCHMARK(BM_Experiment100Runs)->ArgName("exact")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
