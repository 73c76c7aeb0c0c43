#include "core/job/experiment_units.h"

#include <algorithm>
#include <optional>
#include <string>

#include "core/invalid_argument.h"
#include "core/job/design_jobs.h"
#include "core/job/experiment_input_cache.h"
#include "core/job/job_runner.h"

namespace foid {

nlohmann::json ToJson(const JobUnit& unit) {
  return {{"bound_index", unit.bound_index},
          {"first_run", unit.first_run},
          {"run_count", unit.run_count}};
}

JobUnit JobUnitFromJson(const nlohmann::json& document) {
  Require(document.is_object(), "unit", "must be an object {bound_index, first_run, run_count}");
  JobUnit unit;
  const auto read = [&](const char* name, int& value) {
    const auto it = document.find(name);
    Require(it != document.end() && it->is_number_integer(), std::string("unit.") + name,
            "must be an integer");
    value = it->get<int>();
    Require(value >= 0, std::string("unit.") + name, "must be ≥ 0");
  };
  read("bound_index", unit.bound_index);
  read("first_run", unit.first_run);
  read("run_count", unit.run_count);
  return unit;
}

int RunsPerUnitByCost(const JobSpec& spec, int runs_per_unit) {
  if (spec.kind != JobKind::kExperiment ||
      spec.simulation.method != SimulationMethod::kExactRecursion)
    return runs_per_unit;
  const std::int64_t by_samples = (kExactUnitSamples + spec.samples - 1) / spec.samples;
  const std::int64_t runs = std::min<std::int64_t>(by_samples, spec.experiment.runs);
  return static_cast<int>(std::max<std::int64_t>(runs_per_unit, runs));
}

std::vector<JobUnit> PlanJobUnits(const JobSpec& spec, int runs_per_unit) {
  Require(runs_per_unit >= 1, "runs_per_unit", "must be ≥ 1");
  if (spec.placement.part) {
    std::vector<JobUnit> units;
    for (const PartUnit& unit : spec.placement.part->units)
      units.push_back({unit.bound_index, unit.first_run, unit.run_count});
    return units;
  }
  // A minimum-power search is one unit: each power level decides the next.
  if (spec.kind != JobKind::kExperiment || spec.experiment.mode == ExperimentMode::kMinPower)
    return {JobUnit{}};
  std::vector<JobUnit> units;
  const int bound_count = static_cast<int>(ExperimentPowerBounds(spec).size());
  for (int b = 0; b < bound_count; ++b) {
    for (int first = 0; first < spec.experiment.runs; first += runs_per_unit) {
      units.push_back({b, first, std::min(runs_per_unit, spec.experiment.runs - first)});
    }
  }
  return units;
}

nlohmann::json RunJobUnit(const JobSpec& spec, const JobUnit& unit) {
  ExperimentInputCache this_unit_only(1);
  return RunJobUnit(spec, unit, this_unit_only, "");
}

nlohmann::json RunJobUnit(const JobSpec& spec, const JobUnit& unit, ExperimentInputCache& inputs,
                          std::string_view spec_key) {
  if (unit.run_count == 0) return RunJobJson(spec);
  Require(spec.kind == JobKind::kExperiment, "unit.run_count",
          "must be 0 for a job that is not an experiment");
  const std::optional<double> bound =
      ExperimentUnitBound(spec, unit.bound_index, unit.first_run, unit.run_count);
  const ExperimentInput& input = inputs.FindOrDesign(spec_key, unit.bound_index, [&] {
    const PlantModel model = BuildPlantModel(spec.plant, spec.model_ora, spec.sampling_period_s);
    return DesignExperimentInput(spec, model, ResolveFreeParameters(spec, model.oe), bound);
  });
  return RunExperimentRuns(spec, input, unit.bound_index, unit.first_run, unit.run_count);
}

nlohmann::json MergePartUnits(const JobSpec& spec, const std::vector<nlohmann::json>& outputs) {
  Require(spec.placement.part.has_value(), "placement.part", "only a part's units are merged as a part");
  const JobPart& part = *spec.placement.part;
  Require(outputs.size() == part.units.size(), "units", "a part needs every unit it names");
  return {{"kind", ToString(spec.kind)},
          {"status", ToString(JobStatus::kDone)},
          {"part", {{"job", part.parent_job}, {"coordinator", part.coordinator}, {"index", part.index}}},
          {"units", outputs}};
}

JobResult MergeJobUnits(const JobSpec& spec, const std::vector<nlohmann::json>& outputs) {
  Require(!outputs.empty(), "units", "a job needs the output of at least one unit");
  Require(!spec.placement.part, "placement.part", "a part's units are merged by MergePartUnits");
  const bool whole_job = outputs.size() == 1 && outputs.front().contains("kind");
  if (whole_job) return JobResultFromJson(outputs.front());
  Require(spec.kind == JobKind::kExperiment, "units", "only an experiment is split into units");
  const PlantModel model = BuildPlantModel(spec.plant, spec.model_ora, spec.sampling_period_s);
  const std::vector<int> free = ResolveFreeParameters(spec, model.oe);
  JobResult merged = MergeExperimentBounds(spec, model.oe, free, outputs);
  AddJobModel(merged, spec, model, free);
  return merged;
}

}  // namespace foid
