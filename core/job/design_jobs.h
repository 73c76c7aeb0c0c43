#pragma once

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/experiment/monte_carlo.h"
#include "core/job/amplitude_design.h"
#include "core/job/job_result.h"
#include "core/job/job_runner.h"

namespace foid {

/// The design a spec asks for (the SDP at design.power_bound), without the realized signal:
/// what the ORA advisor evaluates candidates along.
SpecDesign DesignSpecInput(const JobSpec& spec, const PlantModel& model,
                           const std::vector<int>& free);

/// The design job's design and the signal it ends in (DesignSignal by the spec's solver),
/// with report.application_hessian set when the spec has an application requirement.
SignalDesign DesignSpecSignal(const JobSpec& spec, const PlantModel& model,
                              const std::vector<int>& free);

/// The `design` job: one SDP input design for the model of the spec and the signal it ends in
/// (DesignSignal: design.signal's family within its amplitude bound). Result keys: spectrum,
/// fim, covariance_bound, objective, application, solver, signal, and amplitude_search with an
/// amplitude bound.
JobResult RunDesignJob(const JobSpec& spec, const PlantModel& model, const std::vector<int>& free);

/// The power bounds an experiment sweeps: experiment.power_bounds, or design.power_bound alone.
std::vector<std::optional<double>> ExperimentPowerBounds(const JobSpec& spec);

/// The input of an experiment at one power bound: the design SDP (least-costly without a
/// bound and with objective min-power), V''app over the free parameters, and the Monte-Carlo
/// setup along the designed spectrum, simulating the plant at plant_ora.
struct ExperimentInput {
  SpecDesign designed;      ///< report is the result's "design" object.
  RealizedSignal signal;    ///< The signal the design ends in (design.signal), with its cost.
  SignalCost cost;
  Eigen::MatrixXd hessian;  ///< V''app by the spec's criterion (the default without one).
  MonteCarloSetup setup;    ///< Only when there is a design.
  int plant_states = 0;
};
ExperimentInput DesignExperimentInput(const JobSpec& spec, const PlantModel& model,
                                      const std::vector<int>& free,
                                      const std::optional<double>& bound);

/// The power bound of an experiment unit (bound_index, runs [first_run, first_run +
/// run_count)); throws InvalidArgument naming the unit's field if the unit lies outside the
/// spec's bounds or runs.
std::optional<double> ExperimentUnitBound(const JobSpec& spec, int bound_index, int first_run,
                                          int run_count);

/// One power bound of an experiment: its design and the Monte-Carlo runs
/// [first_run, first_run + run_count): {"bound_index", "first_run", "row" (power_bound; design
/// and the realized signal in the bound's first unit only; error if the SDP failed), "runs":
/// [...], "plant_states", "application_hessian"}.
nlohmann::json RunExperimentBound(const JobSpec& spec, const PlantModel& model,
                                  const std::vector<int>& free, int bound_index, int first_run,
                                  int run_count);

/// RunExperimentBound with the bound's input already designed (DesignExperimentInput at
/// ExperimentUnitBound's bound): the same output, without solving the SDP again.
nlohmann::json RunExperimentRuns(const JobSpec& spec, const ExperimentInput& input,
                                 int bound_index, int first_run, int run_count);

/// Combines the outputs of RunExperimentBound covering every run of every bound (any order,
/// any split) into the experiment's result; the split does not change a single number.
JobResult MergeExperimentBounds(const JobSpec& spec, const DiscreteOeModel& model,
                                const std::vector<int>& free,
                                const std::vector<nlohmann::json>& outputs);

/// The `experiment` job: for each power bound, design → R Monte-Carlo runs of realize →
/// simulate (plant_ora) → identify; the paper's Table 1-3 layout in monte_carlo.table.
JobResult RunExperimentJob(const JobSpec& spec, const PlantModel& model,
                           const std::vector<int>& free);

}  // namespace foid
