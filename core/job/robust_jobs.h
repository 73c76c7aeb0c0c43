#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "core/design/robust_design.h"
#include "core/job/job_runner.h"

namespace foid {

/// The scenarios of spec.design.robust: for each α_i the model of ScenarioPlant(spec, α_i)
/// through model_ora and ZOH at the spec's sampling time, the spec's free-parameter
/// selection resolved against that model, its FIM basis (noise_variance, fir_length) and
/// its application Hessian by `criterion` (the nominal's).
std::vector<ScenarioRequirement> RobustScenarios(const JobSpec& spec,
                                                 ApplicationCriterion criterion);

/// result.robust of a design (and of an experiment row's design):
/// {"scenarios": [{"alpha", "satisfied", "margin", "power_needed",
///                 "nominal": {"satisfied", "margin", "power_needed"}}],
///  "nominal_power", "robust_power", "price_of_robustness" (null unless both solved),
///  "objective": {"name", "nominal", "robust"}, "nominal_status"}.
/// Powers are (input units)²; margins dimensionless (ApplicationCheck).
nlohmann::json RobustJson(const JobSpec& spec, const RobustDesign& design);

}  // namespace foid
