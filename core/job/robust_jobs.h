#pragma once

#include <vector>

#include "core/design/robust_design.h"
#include "core/job/design_result.h"
#include "core/job/job_runner.h"

namespace foid {

/// The scenarios of spec.design.robust: for each α_i the model of ScenarioPlant(spec, α_i)
/// through model_ora and ZOH at the spec's sampling time, the spec's free-parameter
/// selection resolved against that model, its FIM basis (noise_variance, fir_length) and
/// its application Hessian by `criterion` (the nominal's).
std::vector<ScenarioRequirement> RobustScenarios(const JobSpec& spec,
                                                 ApplicationCriterion criterion);

/// result.robust of a design (and of an experiment row's design): each scenario's check of
/// the robust and of the nominal design, both powers, the price of robustness (null unless
/// both solved), the objective of each and the nominal's status.
result::Robust RobustResult(const JobSpec& spec, const RobustDesign& design);

}  // namespace foid
