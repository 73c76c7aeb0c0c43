#include "core/job/min_power_jobs.h"

#include "core/experiment/min_power_search.h"
#include "core/job/design_jobs.h"

namespace foid {
namespace {

result::MinPowerStep StepResult(const MinPowerStep& step) {
  return {step.power, step.scale, step.grid_index, step.inside, step.failed_runs, step.inside_fraction};
}

result::MinPower MinPowerResult(const JobSpec& spec, const MinPowerSearchResult& search) {
  result::MinPower out;
  out.found = search.found;
  out.message = search.message;
  out.asymptotic_power = search.asymptotic_power;
  out.probability = spec.experiment.min_power.probability;
  out.relative_tolerance = spec.experiment.min_power.relative_tolerance;
  out.max_steps = spec.experiment.min_power.max_steps;
  out.runs = spec.experiment.runs;
  for (const MinPowerStep& step : search.steps) out.steps.push_back(StepResult(step));
  if (!search.found) return out;
  out.monte_carlo_power = search.monte_carlo_power;
  out.ratio = search.ratio;
  out.inside_fraction = search.steps[search.answer_step].inside_fraction;
  // The level one grid step lower, where the share fell short: the answer's resolution.
  out.below = StepResult(search.steps[search.below_step]);
  out.confidence_interval = result::ConfidenceInterval{"wilson", 0.95, search.interval.low, search.interval.high};
  return out;
}

}  // namespace

JobResult RunMinPowerExperiment(const JobSpec& spec, const PlantModel& model,
                                const std::vector<int>& free) {
  const ExperimentInput input = DesignExperimentInput(spec, model, free, std::nullopt);
  ExperimentResult result;
  result.monte_carlo.runs = spec.experiment.runs;
  result.monte_carlo.seed = spec.experiment.seed;
  result.monte_carlo.plant_states = input.plant_states;
  result.monte_carlo.least_costly_design = input.designed.report;
  result.application_hessian = input.hessian;
  std::optional<JobError> error = input.designed.error;
  if (!error) {
    const MinPowerSearchResult search =
        SearchMinimumPower(input.setup, spec.experiment.runs, spec.experiment.min_power);
    result.monte_carlo.min_power = MinPowerResult(spec, search);
    if (!search.found) error = JobError{"experiment.max_steps", search.message};
  }
  return FinishedJob(JobKind::kExperiment, std::move(error), std::move(result));
}

}  // namespace foid
