#pragma once

#include <nlohmann/json.hpp>

#include "core/job/job_runner.h"
#include "core/job/job_spec.h"

namespace foid::client::testing {

// The identification example of docs/client.md "Export", in-process: examples/simulate_alpha_0.9.json's data
// (500 samples, noise variance 0.1, seeds 7 and 11) identified with b0 and b1 free, as
// examples/identify_alpha_0.9.json does, and with the fractional fit of k, T, α when
// `fractional` is set (the fit's estimate.fractional).
inline nlohmann::json RunSmallIdentification(bool fractional) {
  const nlohmann::json simulated = RunJobJson(ParseJobSpec(nlohmann::json::parse(R"({
    "kind": "simulate",
    "plant": {"gain": 1.0, "time_constant": 1.0, "alpha": 0.9},
    "model_ora": {"band": [0.1, 100.0], "pairs": 1},
    "sampling_time": 0.05, "samples": 500, "noise_variance": 0.1, "noise_seed": 7,
    "input": {"type": "white", "power": 1000.0, "seed": 11},
    "simulation": {"method": "exact"}})")));
  nlohmann::json spec = nlohmann::json::parse(R"({
    "kind": "identify",
    "plant": {"gain": 1.0, "time_constant": 1.0, "alpha": 0.9},
    "model_ora": {"band": [0.1, 100.0], "pairs": 1},
    "sampling_time": 0.05,
    "model": {"free": "numerator"}})");
  spec["data"] = {{"u", simulated["result"]["simulation"]["u"]}, {"y", simulated["result"]["simulation"]["y"]}};
  if (fractional) spec["identification"] = {{"estimate", {"gain", "time_constant", "alpha"}}};
  return RunJobJson(ParseJobSpec(spec));
}

inline const nlohmann::json& SmallIdentificationResult() {
  static const nlohmann::json result = RunSmallIdentification(false);
  return result;
}

inline const nlohmann::json& SmallFractionalIdentificationResult() {
  static const nlohmann::json result = RunSmallIdentification(true);
  return result;
}

}  // namespace foid::client::testing
