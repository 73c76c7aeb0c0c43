#pragma once

#include "core/job/job_spec.h"
#include "core/job/json_reader.h"

namespace foid {

/// The "design.robust" section: {"alpha": [α…]} or {"alpha_interval": [lo, hi],
/// "scenarios": K}. Rules (errors name the field): every α finite and in (0, 2); an interval
/// with 0 < lo < hi < 2 and a whole K ≥ 2 (K ≤ 16 and the model size of each scenario are
/// checked with the other work bounds); the plant in the inertial form k/(T s^α + 1) (the
/// scenarios replace its α); the application set as a constraint, with a computed criterion
/// (a given Hessian belongs to the nominal model alone). Reads after the application section.
void ReadRobustSection(JsonObjectReader robust, JobSpec& spec);

/// The spec's plant with its fractional order α replaced by `alpha` (the terms of order
/// spec.alpha; the spec must have the inertial form).
FractionalTransferFunction ScenarioPlant(const JobSpec& spec, double alpha);

}  // namespace foid
