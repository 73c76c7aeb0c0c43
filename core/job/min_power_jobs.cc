#include "core/job/min_power_jobs.h"

#include "core/experiment/min_power_search.h"
#include "core/job/design_jobs.h"
#include "core/job/json_matrix.h"

namespace foid {
namespace {

using nlohmann::json;

json StepJson(const MinPowerStep& step) {
  return {{"power", step.power},
          {"scale", step.scale},
          {"grid_index", step.grid_index},
          {"inside", step.inside},
          {"failed_runs", step.failed_runs},
          {"inside_fraction", step.inside_fraction}};
}

json MinPowerJson(const JobSpec& spec, const MinPowerSearchResult& search) {
  json steps = json::array();
  for (const MinPowerStep& step : search.steps) steps.push_back(StepJson(step));
  json out = {{"found", search.found},
              {"message", search.message},
              {"asymptotic_power", search.asymptotic_power},
              {"probability", spec.experiment.min_power.probability},
              {"relative_tolerance", spec.experiment.min_power.relative_tolerance},
              {"max_steps", spec.experiment.min_power.max_steps},
              {"runs", spec.experiment.runs},
              {"steps", std::move(steps)},
              {"monte_carlo_power", nullptr},
              {"ratio", nullptr},
              {"below", nullptr},
              {"confidence_interval", nullptr}};
  if (!search.found) return out;
  const MinPowerStep& answer = search.steps[search.answer_step];
  out["monte_carlo_power"] = search.monte_carlo_power;
  out["ratio"] = search.ratio;
  out["inside_fraction"] = answer.inside_fraction;
  // The level one grid step lower, where the share fell short: the answer's resolution.
  out["below"] = StepJson(search.steps[search.below_step]);
  out["confidence_interval"] = {{"method", "wilson"},
                                {"level", 0.95},
                                {"low", search.interval.low},
                                {"high", search.interval.high}};
  return out;
}

}  // namespace

json RunMinPowerExperiment(const JobSpec& spec, const PlantModel& model,
                           const std::vector<int>& free) {
  const ExperimentInput input = DesignExperimentInput(spec, model, free, std::nullopt);
  json monte_carlo = {{"runs", spec.experiment.runs},
                      {"seed", spec.experiment.seed},
                      {"plant_states", input.plant_states},
                      {"table", json::array()},
                      {"least_costly_design", input.designed.design_json}};
  json error = input.designed.error;
  if (error.is_null()) {
    const MinPowerSearchResult search =
        SearchMinimumPower(input.setup, spec.experiment.runs, spec.experiment.min_power);
    monte_carlo["min_power"] = MinPowerJson(spec, search);
    if (!search.found) error = {{"field", "experiment.max_steps"}, {"rule", search.message}};
  }
  return {{"kind", "experiment"},
          {"status", error.is_null() ? "done" : "failed"},
          {"error", error},
          {"result", {{"monte_carlo", std::move(monte_carlo)},
                      {"application_hessian", MatrixJson(input.hessian)}}}};
}

}  // namespace foid
