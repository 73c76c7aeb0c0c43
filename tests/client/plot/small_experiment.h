#pragma once

#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "core/job/job_runner.h"
#include "core/job/job_spec.h"
#include "tests/support/required_tool.h"

namespace foid::client::testing {

// For a plot test on a machine without gnuplot: skips naming the package, or fails under CI
// (tests/support/required_tool.h). The caller returns.
inline void SkipOrFailWithoutGnuplot() {
  test_support::SkipOrFailWithoutTool("gnuplot", "not installed (Debian: gnuplot-nox)");
}

// The paper's α = 1.1 case (four free parameters) at two bounds and 12 runs with the exact
// recursion: the smallest experiment that still has every figure's features.
inline const nlohmann::json& SmallExperimentResult() {
  static const nlohmann::json result = RunJobJson(ParseJobSpec(nlohmann::json::parse(R"({
    "kind": "experiment",
    "plant": {"gain": 1.0, "time_constant": 1.0, "alpha": 1.1},
    "model_ora": {"band": [0.1, 100.0], "pairs": 1},
    "plant_ora": {"band": [0.001, 1000.0], "pairs": 4},
    "sampling_time": 0.05, "samples": 300, "noise_variance": 0.1,
    "model": {"free": "all"},
    "design": {"objective": "A", "fir_length": 10,
               "application": {"gamma": 100, "confidence": 0.95, "mode": "check"}},
    "simulation": {"method": "exact"},
    "experiment": {"runs": 12, "seed": 3, "power_bounds": [1, 100]}})")));
  return result;
}

}  // namespace foid::client::testing
