// Model build: fractional plant → ORA → state space → ZOH → OE polynomials, as a job does
// it, for the paper's one-pair models and high-fidelity plants.
#include <benchmark/benchmark.h>

#include "core/model/continuous_model.h"
#include "core/model/zero_order_hold.h"

namespace {

void BM_BuildModel(benchmark::State& state) {
  const double alpha = static_cast<double>(state.range(0)) / 10.0;
  foid::OraOptions options;
  options.pairs = static_cast<int>(state.range(1));
  if (options.pairs > 1) {
    options.band_low_rad_s = 1e-3;
    options.band_high_rad_s = 1e3;
  }
  const foid::FractionalTransferFunction plant = foid::FractionalInertialPlant(1.0, 1.0, alpha);
  for (auto _ : state) {
    const foid::ContinuousModel model = foid::ApproximateFractionalPlant(plant, options);
    const foid::DiscreteOeModel oe =
        foid::OeModelFromStateSpace(foid::DiscretizeZeroOrderHold(model.state_space, 0.05));
    benchmark::DoNotOptimize(oe.b.data());
  }
}
BENCHMARK(BM_BuildModel)
    ->ArgNames({"alpha_x10", "pairs"})
    ->Args({10, 1})
    ->Args({9, 1})
    ->Args({11, 1})
    ->Args({9, 9})
    ->Args({11, 9})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
