#pragma once

// Task frames for the worker tests, built from the committed examples.

#include <chrono>
#include <fstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace foid::server::testing {

// A deadline or wait no healthy test gets near, even under AddressSanitizer.
inline constexpr auto kGenerousTimeout = std::chrono::seconds(120);

inline nlohmann::json ReadExample(const std::string& name) {
  std::ifstream file(std::string(FOID_EXAMPLES) + "/" + name);
  if (!file) throw std::runtime_error("cannot open example " + name);
  return nlohmann::json::parse(file);
}

inline nlohmann::json WholeJobUnit() {
  return {{"bound_index", 0}, {"first_run", 0}, {"run_count", 0}};
}

inline std::string TaskPayload(const nlohmann::json& spec, const nlohmann::json& unit) {
  return nlohmann::json{{"spec", spec}, {"unit", unit}}.dump();
}

// examples/design_alpha_1.0.json: one SDP, a few tens of milliseconds.
inline std::string DesignTask() {
  return TaskPayload(ReadExample("design_alpha_1.0.json"), WholeJobUnit());
}

// The paper's α = 0.9 experiment at one power bound (δ = 170), cut to `runs` Monte-Carlo
// runs in one unit: CPU-bound, roughly 25 ms per run in a release build.
inline nlohmann::json ExperimentSpec(int runs) {
  nlohmann::json spec = ReadExample("paper_experiment_alpha_0.9.json");
  spec["experiment"]["runs"] = runs;
  spec["experiment"]["power_bounds"] = {170};
  return spec;
}

inline std::string ExperimentTask(int runs) {
  return TaskPayload(ExperimentSpec(runs),
                     {{"bound_index", 0}, {"first_run", 0}, {"run_count", runs}});
}

// A task that keeps a worker busy far longer than any test waits (about two minutes).
inline std::string LongTask() { return ExperimentTask(5000); }

// examples/simulate_alpha_0.9.json at the largest allowed length (10^7 samples): its input
// signal alone is 80 MB, so under a 64 MiB address-space limit it fails at once.
inline std::string HugeSimulationTask() {
  nlohmann::json spec = ReadExample("simulate_alpha_0.9.json");
  spec["samples"] = 10'000'000;
  spec["simulation"]["method"] = "exact";
  return TaskPayload(spec, WholeJobUnit());
}

}  // namespace foid::server::testing
