#pragma once

#include <nlohmann/json.hpp>

#include "core/job/job_runner.h"

namespace foid {

/// The `design` job: one SDP input design for the model of the spec (result keys:
/// spectrum, fim, covariance_bound, objective, application, solver).
nlohmann::json RunDesignJob(const JobSpec& spec, const PlantModel& model,
                            const std::vector<int>& free);

/// The `experiment` job: for each power bound, design → R Monte-Carlo runs of realize →
/// simulate (plant_ora) → identify; the paper's Table 1-3 layout in monte_carlo.table.
nlohmann::json RunExperimentJob(const JobSpec& spec, const PlantModel& model,
                                const std::vector<int>& free);

}  // namespace foid
