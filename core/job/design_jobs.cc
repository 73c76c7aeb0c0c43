#include "core/job/design_jobs.h"

#include <algorithm>
#include <utility>
#include <string>

#include "core/design/input_design.h"
#include "core/design/fisher_information.h"
#include "core/simulation/input_realization.h"
#include "core/job/signal_jobs.h"
#include "core/invalid_argument.h"
#include "core/job/job_work_bounds.h"
#include "core/job/json_archive.h"
#include "core/job/result_parts.h"
#include "core/job/min_power_jobs.h"
#include "core/job/monte_carlo_json.h"
#include "core/job/robust_jobs.h"
#include "core/experiment/monte_carlo.h"

namespace foid {
namespace {

using nlohmann::json;


DesignSolverOptions SolverOptions(const JobSpec& spec) {
  DesignSolverOptions options;
  options.backend = spec.design.solver;
  return options;
}

ApplicationCriterion CriterionOf(const JobSpec& spec) {
  return spec.design.criterion == DesignCriterion::kFrequencyError
             ? ApplicationCriterion::kFrequencyError
             : ApplicationCriterion::kRelativeFrequencyError;
}

Eigen::MatrixXd ApplicationHessianOf(const JobSpec& spec, const PlantModel& model,
                                     const std::vector<int>& free) {
  if (spec.design.criterion == DesignCriterion::kHessian) return spec.design.hessian;
  return ApplicationHessian(model.oe, free, CriterionOf(spec));
}

ApplicationRequirement Requirement(const JobSpec& spec, const Eigen::MatrixXd& hessian) {
  return ApplicationRequirement{spec.design.gamma, spec.design.confidence, hessian};
}

// The requirement the realized signal is checked against: the spec's, when it has one.
std::optional<ApplicationRequirement> RequirementOf(const JobSpec& spec,
                                                    const Eigen::MatrixXd& hessian) {
  if (!spec.design.has_application) return std::nullopt;
  return Requirement(spec, hessian);
}

// A design that did not carry the requirement as a constraint is still checked against it.
void CheckIfUnconstrained(const JobSpec& spec, const FisherInformationBasis& basis,
                          const Eigen::MatrixXd& hessian, InputDesign& design) {
  if (design.application || design.c.empty() || hessian.size() == 0) return;
  design.application = CheckApplication(basis, design.c, spec.samples, Requirement(spec, hessian));
}

InputDesignProblem DesignProblemOf(const JobSpec& spec, const Eigen::MatrixXd& hessian) {
  InputDesignProblem problem;
  problem.objective = spec.design.objective;
  problem.samples = spec.samples;
  problem.power_bound = spec.design.power_bound;
  problem.spectrum_bound = spec.design.spectrum_bound;
  problem.prior_information = PriorInformationOf(spec);
  if (spec.design.has_application && spec.design.constrain_application) {
    problem.application = Requirement(spec, hessian);
  }
  return problem;
}

// DesignInput, or with design.robust the robust design beside its nominal twin.
struct SolvedDesign {
  InputDesign design;
  std::optional<result::Robust> robust;
};
SolvedDesign SolveDesign(const JobSpec& spec, const FisherInformationBasis& basis,
                         InputDesignProblem problem) {
  if (!spec.design.robust) return {DesignInput(basis, problem, SolverOptions(spec)), std::nullopt};
  problem.scenarios = RobustScenarios(spec, CriterionOf(spec));
  RobustDesign design = DesignRobustInput(basis, problem, SolverOptions(spec));
  result::Robust robust = RobustResult(spec, design);
  return {std::move(design.robust), std::move(robust)};
}

bool Solved(const InputDesign& design) { return !design.c.empty(); }

MonteCarloSetup MonteCarloSetupOf(const JobSpec& spec, const std::vector<double>& spectrum,
                                  const StateSpace& plant, const DiscreteOeModel& model,
                                  const std::vector<int>& free, const Eigen::MatrixXd& hessian) {
  MonteCarloSetup setup;
  setup.spectrum = spectrum;
  setup.plant = plant;
  setup.model = model;
  setup.free = free;
  setup.samples = spec.samples;
  setup.sampling_period_s = spec.sampling_period_s;
  setup.noise_variance = spec.noise_variance;
  setup.simulation = spec.simulation;
  setup.identification = spec.identification;
  setup.seed = spec.experiment.seed;
  setup.application_hessian = hessian;
  setup.gamma = spec.design.gamma;
  return setup;
}

JobError SolverError(const InputDesign& design) {
  if (design.field != "design") return {design.field, design.reason};
  return {design.field, std::string("the design SDP ended ") + ToString(design.status) +
                            (design.reason.empty() ? "" : ": " + design.reason)};
}

// The SDP of `problem` solved for the spec, checked and described as the design job reports
// it: what the design job, the advisor and each power bound of an experiment share.
SpecDesign SolveSpecDesign(const JobSpec& spec, const FisherInformationBasis& basis,
                           const Eigen::MatrixXd& hessian, const InputDesignProblem& problem) {
  SolvedDesign solved = SolveDesign(spec, basis, problem);
  SpecDesign out;
  out.design = std::move(solved.design);
  CheckIfUnconstrained(spec, basis, hessian, out.design);
  out.report = DesignResultOf(out.design, spec.design.objective);
  out.report.robust = std::move(solved.robust);
  if (!Solved(out.design)) out.error = SolverError(out.design);
  return out;
}

}  // namespace

SpecDesign DesignSpecInput(const JobSpec& spec, const PlantModel& model,
                           const std::vector<int>& free) {
  const FisherInformationBasis basis =
      ComputeFisherInformationBasis(model.oe, free, spec.noise_variance, spec.design.fir_length);
  const Eigen::MatrixXd hessian = spec.design.has_application
                                      ? ApplicationHessianOf(spec, model, free)
                                      : Eigen::MatrixXd();
  SpecDesign out = SolveSpecDesign(spec, basis, hessian, DesignProblemOf(spec, hessian));
  if (spec.design.has_application) out.report.application_hessian = hessian;
  return out;
}

SignalDesign DesignSpecSignal(const JobSpec& spec, const PlantModel& model,
                              const std::vector<int>& free) {
  const FisherInformationBasis basis =
      ComputeFisherInformationBasis(model.oe, free, spec.noise_variance, spec.design.fir_length);
  const Eigen::MatrixXd hessian = spec.design.has_application
                                      ? ApplicationHessianOf(spec, model, free)
                                      : Eigen::MatrixXd();
  SignalDesign out = DesignSignal(
      spec, model.oe, free, DesignProblemOf(spec, hessian), RequirementOf(spec, hessian),
      [&](const InputDesignProblem& problem) { return SolveSpecDesign(spec, basis, hessian, problem); });
  if (spec.design.has_application) out.designed.report.application_hessian = hessian;
  return out;
}

JobResult RunDesignJob(const JobSpec& spec, const PlantModel& model, const std::vector<int>& free) {
  SignalDesign out = DesignSpecSignal(spec, model, free);
  DesignJobResult result;
  result.design = std::move(out.designed.report);
  if (!out.steps.empty()) result.design.amplitude_search = std::move(out.steps);
  if (!out.designed.error) result.design.signal = SignalResult(out.signal, out.cost);
  return FinishedJob(JobKind::kDesign, out.designed.error, std::move(result));
}

std::vector<std::optional<double>> ExperimentPowerBounds(const JobSpec& spec) {
  std::vector<std::optional<double>> bounds;
  for (double bound : spec.experiment.power_bounds) bounds.emplace_back(bound);
  if (bounds.empty()) bounds.push_back(spec.design.power_bound);
  return bounds;
}

ExperimentInput DesignExperimentInput(const JobSpec& spec, const PlantModel& model,
                                      const std::vector<int>& free,
                                      const std::optional<double>& bound) {
  const FisherInformationBasis basis =
      ComputeFisherInformationBasis(model.oe, free, spec.noise_variance, spec.design.fir_length);
  ExperimentInput input;
  // Θapp is counted with the spec's criterion, or the default one if no requirement is set.
  input.hessian = ApplicationHessianOf(spec, model, free);
  const PlantModel plant = BuildPlantModel(spec.plant, spec.plant_ora, spec.sampling_period_s);
  input.plant_states = plant.continuous.state_space.states();
  InputDesignProblem problem = DesignProblemOf(spec, input.hessian);
  problem.power_bound = bound;
  SignalDesign designed = DesignSignal(
      spec, model.oe, free, problem, Requirement(spec, input.hessian),
      [&](const InputDesignProblem& p) { return SolveSpecDesign(spec, basis, input.hessian, p); });
  input.designed = std::move(designed.designed);
  if (!designed.steps.empty()) input.designed.report.amplitude_search = std::move(designed.steps);
  if (input.designed.error) return input;
  input.signal = std::move(designed.signal);
  input.cost = std::move(designed.cost);
  input.setup = MonteCarloSetupOf(spec, input.designed.design.c, plant.continuous.state_space,
                                  model.oe, free, input.hessian);
  if (spec.design.signal.family != SignalFamily::kGaussian) {
    input.setup.fixed_input = input.signal.deviation;  // every run plays the same period
    // The lead-in brings the plant to its periodic steady state; the estimate counts the rest.
    input.setup.identification.warm_up_samples = static_cast<long>(input.signal.lead_in);
  } else {
    input.setup.amplitude_bound = spec.design.signal.amplitude_bound;
  }
  return input;
}

std::optional<double> ExperimentUnitBound(const JobSpec& spec, int bound_index, int first_run,
                                          int run_count) {
  const std::vector<std::optional<double>> bounds = ExperimentPowerBounds(spec);
  Require(bound_index >= 0 && bound_index < static_cast<int>(bounds.size()), "unit.bound_index",
          "must index experiment.power_bounds (0.." + std::to_string(bounds.size() - 1) + ")");
  Require(first_run >= 0 && run_count >= 0 && first_run + run_count <= spec.experiment.runs,
          "unit.first_run", "the runs must lie within experiment.runs");
  return bounds[bound_index];
}

json RunExperimentBound(const JobSpec& spec, const PlantModel& model, const std::vector<int>& free,
                        int bound_index, int first_run, int run_count) {
  const std::optional<double> bound = ExperimentUnitBound(spec, bound_index, first_run, run_count);
  return RunExperimentRuns(spec, DesignExperimentInput(spec, model, free, bound), bound_index,
                           first_run, run_count);
}

json RunExperimentRuns(const JobSpec& spec, const ExperimentInput& input, int bound_index,
                       int first_run, int run_count) {
  const std::optional<double> bound = ExperimentUnitBound(spec, bound_index, first_run, run_count);
  const std::size_t bound_count = ExperimentPowerBounds(spec).size();
  // The bound's design is carried by its first unit only, whose row the merge keeps: copies in
  // the other units made a 10^4-run experiment's 400 unit outputs twice as long to store,
  // parse and merge.
  result::ExperimentRow row;
  row.power_bound = bound;
  if (first_run == 0) row.design = input.designed.report;
  json runs = json::array();
  if (input.designed.error) {
    row.error = input.designed.error;
  } else {
    // The input a user takes to the lab (and `foid export` to MATLAB); each Monte-Carlo run
    // draws its own realization from the same spectrum. Carried by the bound's first unit too,
    // and only while the experiment's signals together are no longer than the longest
    // simulation a job may ask for: power bounds × samples may reach 10^9, and a result that
    // size could not be stored or sent.
    if (first_run == 0 && static_cast<std::int64_t>(bound_count) * spec.samples <=
                              kMaximumExperimentSignalSamples)
      row.signal = SignalResult(input.signal, input.cost);
    for (const MonteCarloRun& run : RunMonteCarloTrials(input.setup, first_run, run_count))
      runs.push_back(ToJson(run));
  }
  return {{"bound_index", bound_index},
          {"first_run", first_run},
          {"row", ToJson(row)},
          {"runs", runs},
          {"plant_states", input.plant_states},
          {"application_hessian", WriteJsonValue(input.hessian)}};
}

JobResult MergeExperimentBounds(const JobSpec& spec, const DiscreteOeModel& model,
                                const std::vector<int>& free, const std::vector<json>& outputs) {
  const std::size_t bound_count = ExperimentPowerBounds(spec).size();
  Require(!outputs.empty(), "units", "an experiment needs the output of every unit");
  std::vector<std::optional<result::ExperimentRow>> rows(bound_count);
  std::vector<std::vector<MonteCarloRun>> runs(bound_count);
  for (const json& output : outputs) {
    const std::size_t b = output.at("bound_index").get<std::size_t>();
    Require(b < bound_count, "units.bound_index", "must index experiment.power_bounds");
    // The first unit's row carries the bound's design and realized input.
    if (output.at("first_run").get<int>() == 0)
      rows[b] = FromJson<result::ExperimentRow>(output.at("row"), "units.row");
    for (const json& run : output.at("runs")) runs[b].push_back(MonteCarloRunFromJson(run));
  }
  ExperimentResult result;
  result::MonteCarlo& monte_carlo = result.monte_carlo;
  monte_carlo.runs = spec.experiment.runs;
  monte_carlo.seed = spec.experiment.seed;
  monte_carlo.plant_states = outputs.front().at("plant_states").get<int>();
  ReadJsonValue(outputs.front().at("application_hessian"), "units.application_hessian",
                result.application_hessian);
  MonteCarloSetup setup;  // SummarizeMonteCarlo reads only θ0 and the free indices.
  setup.model = model;
  setup.free = free;
  for (std::size_t b = 0; b < bound_count; ++b) {
    Require(rows[b].has_value(), "units",
            "the first unit (run 0) of power bound " + std::to_string(b) + " is missing");
    result::ExperimentRow row = std::move(*rows[b]);
    if (!row.error) {
      std::sort(runs[b].begin(), runs[b].end(),
                [](const MonteCarloRun& x, const MonteCarloRun& y) { return x.index < y.index; });
      for (int r = 0; r < spec.experiment.runs; ++r) {
        Require(r < static_cast<int>(runs[b].size()) && runs[b][r].index == r, "units",
                "run " + std::to_string(r) + " of power bound " + std::to_string(b) +
                    " is missing or duplicated");
      }
      Require(static_cast<int>(runs[b].size()) == spec.experiment.runs, "units",
              "power bound " + std::to_string(b) + " has more runs than experiment.runs");
      const MonteCarloSummary summary = SummarizeMonteCarlo(setup, runs[b]);
      result::RowStatistics statistics{summary.mape_percent,       summary.mean_estimate,
                                       summary.standard_deviation, summary.inside_share,
                                       summary.mean_sample_power,  summary.max_instantaneous_power,
                                       summary.failed_runs,        {}};
      for (const MonteCarloRun& run : runs[b]) statistics.estimates.push_back(run.theta);
      monte_carlo.mape = statistics.mape;
      monte_carlo.inside_share = statistics.inside_share;
      row.statistics = std::move(statistics);
    }
    monte_carlo.table.push_back(std::move(row));
  }
  // A row's failure is reported in its row; the experiment is done when any row was solved.
  const bool any_row_solved = monte_carlo.mape.has_value();
  JobResult out = FinishedJob(JobKind::kExperiment, std::nullopt, std::move(result));
  if (!any_row_solved) out.status = JobStatus::kFailed;
  return out;
}

JobResult RunExperimentJob(const JobSpec& spec, const PlantModel& model, const std::vector<int>& free) {
  if (spec.experiment.mode == ExperimentMode::kMinPower) return RunMinPowerExperiment(spec, model, free);
  std::vector<json> outputs;
  const int bound_count = static_cast<int>(ExperimentPowerBounds(spec).size());
  for (int b = 0; b < bound_count; ++b)
    outputs.push_back(RunExperimentBound(spec, model, free, b, 0, spec.experiment.runs));
  return MergeExperimentBounds(spec, model.oe, free, outputs);
}

}  // namespace foid
