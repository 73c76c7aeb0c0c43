#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "core/model/continuous_model.h"
#include "core/model/discrete_oe_model.h"
#include "core/job/job_result.h"
#include "core/job/job_spec.h"

namespace foid {

/// A plant's model at one fidelity: the rational approximation, its ZOH discretization and
/// the OE polynomials (θ0 = oe.Theta()).
struct PlantModel {
  ContinuousModel continuous;
  StateSpace discrete;
  DiscreteOeModel oe;
};

PlantModel BuildPlantModel(const FractionalTransferFunction& plant, const OraOptions& ora,
                           double sampling_period_s);

/// The θ indices a spec frees, checked against the model's structure ("model.free").
std::vector<int> ResolveFreeParameters(const JobSpec& spec, const DiscreteOeModel& model);

/// `foid model`: {"model": {"continuous": {num, den, poles, zeros, states},
///                          "discrete": {b, f, nk, ts, dc_gain}}}.
nlohmann::json ModelReport(const JobSpec& spec);

/// Runs a job of any kind in this process (docs/results.md); `job` and `timing` are the
/// caller's. Throws InvalidArgument only for inputs that the spec alone could not reveal
/// (e.g. a free index out of range); outcomes (an infeasible design, a failed integration)
/// are a failed result.
JobResult RunJob(const JobSpec& spec);

/// ToJson(RunJob(spec)): what `foid run --json` prints and a worker returns.
nlohmann::json RunJobJson(const JobSpec& spec);

/// Sets result.model (the OE model at model_ora, θ0, free, the ORA model behind it) and
/// result.setup (the spec's model part in spec form, with the numbers a plot needs).
void AddJobModel(JobResult& job, const JobSpec& spec, const PlantModel& model,
                 const std::vector<int>& free);

}  // namespace foid
