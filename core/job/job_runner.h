#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "core/model/continuous_model.h"
#include "core/model/discrete_oe_model.h"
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

/// Runs a simulate or identify job in this process and returns the result object of
/// docs/design.md §4 without the envelope fields the caller owns (job id, timing):
/// {"kind", "status": "done"|"failed", "error", "result": {...}}. Throws InvalidArgument
/// only for inputs that the spec alone could not reveal (e.g. a free index out of range).
nlohmann::json RunJob(const JobSpec& spec);

/// Adds result.model {b, f, nk, ts, theta0, free} to a job's output unless it has one, and
/// result.setup: {plant {num, den}, model_ora, plant_ora, sampling_time, samples,
/// noise_variance, design {gamma, confidence, power_bound, signal_seed}}, a model spec (ParseModelSpec
/// reads it) with the numbers a plot of the result needs besides.
void AddJobModel(nlohmann::json& job_output, const JobSpec& spec, const PlantModel& model,
                 const std::vector<int>& free);

}  // namespace foid
