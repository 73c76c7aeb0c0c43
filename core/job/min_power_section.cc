#include "core/job/min_power_section.h"

#include <string>

#include "core/invalid_argument.h"

namespace foid {
namespace {

constexpr int kMaximumSearchSteps = 100;

// The search scales the least-costly spectrum, so every field that fixes a power is refused.
void RequireSearchableDesign(const JsonObjectReader& experiment, const JobSpec& spec) {
  const std::string rule = "is not used by experiment.mode \"min-power\" (the search sets the power)";
  Require(!experiment.Has("power_bounds"), "experiment.power_bounds", rule);
  Require(!spec.design.power_bound, "design.power_bound", rule);
  Require(!spec.design.spectrum_bound, "design.spectrum_bound", rule);
  Require(spec.design.has_application, "design.application",
          "is required by experiment.mode \"min-power\" (the set the estimates must land in)");
  Require(spec.design.objective == DesignObjective::kMinPower, "design.objective",
          "must be \"min-power\" for experiment.mode \"min-power\" (the search scales the "
          "least-costly spectrum)");
}

}  // namespace

void ReadMinPowerFields(JsonObjectReader& experiment, JobSpec& spec) {
  const std::string mode = experiment.OptionalString("mode").value_or("table");
  Require(mode == "table" || mode == "min-power", "experiment.mode",
          "must be \"table\" or \"min-power\" (got \"" + mode + "\")");
  spec.experiment.mode = mode == "min-power" ? ExperimentMode::kMinPower : ExperimentMode::kTable;
  if (spec.experiment.mode == ExperimentMode::kTable) {
    for (const char* key : {"probability", "relative_tolerance", "max_steps"})
      Require(!experiment.Has(key), experiment.PathOf(key), "is for experiment.mode \"min-power\"");
    return;
  }
  RequireSearchableDesign(experiment, spec);
  MinPowerSearchOptions& out = spec.experiment.min_power;
  out.probability = experiment.OptionalNumber("probability").value_or(out.probability);
  Require(out.probability > 0.0 && out.probability < 1.0, "experiment.probability",
          "must be in (0, 1) (got " + FormatValue(out.probability) + ")");
  out.relative_tolerance =
      experiment.OptionalNumber("relative_tolerance").value_or(out.relative_tolerance);
  Require(out.relative_tolerance >= 1e-4 && out.relative_tolerance <= 1.0,
          "experiment.relative_tolerance",
          "must be from 1e-4 to 1 (got " + FormatValue(out.relative_tolerance) + ")");
  if (auto steps = experiment.OptionalInteger("max_steps")) {
    Require(*steps >= 2 && *steps <= kMaximumSearchSteps, "experiment.max_steps",
            "must be an integer from 2 to " + std::to_string(kMaximumSearchSteps) + " (got " +
                std::to_string(*steps) + ")");
    out.max_steps = static_cast<int>(*steps);
  }
}

}  // namespace foid
