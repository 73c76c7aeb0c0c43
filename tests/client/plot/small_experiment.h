#pragma once

#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "core/job/job_runner.h"
#include "core/job/job_spec.h"

namespace foid::client::testing {

// Whether `program` is on PATH (the plot tests skip, naming the package, when it is not).
inline bool HaveProgram(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

// The paper's α = 1.1 case (four free parameters) at two bounds and 12 runs with the exact
// recursion: the smallest experiment that still has every figure's features.
inline const nlohmann::json& SmallExperimentResult() {
  static const nlohmann::json result = RunJob(ParseJobSpec(nlohmann::json::parse(R"({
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
