#pragma once

// Readers of the identify-only parts of a job spec (for ParseJobSpec, core/job/job_spec.cc):
// "model.structure" (an OE fit from the data alone) and "identification.estimate" (a direct
// fit of k, T and α). Each throws InvalidArgument naming the field and the rule.

#include <vector>

#include <nlohmann/json.hpp>

#include "core/identification/fractional_order_fit.h"
#include "core/identification/oe_initialization.h"
#include "core/job/job_spec.h"
#include "core/job/json_reader.h"

namespace foid {

/// True when the document's "model" object has a "structure" (then the job has no plant).
bool HasModelStructure(const nlohmann::json& document);

/// {"nb": …, "nf": …, "nk": …}: nb and nf required, nk defaults to 1 (MATLAB's oe); the
/// ranges of ValidateOeStructure (the bound against N is checked with the data).
OeStructure ReadModelStructure(JsonObjectReader structure);

/// A non-empty list of distinct names out of "gain", "time_constant", "alpha".
std::vector<FractionalParameter> ReadFractionalEstimate(const nlohmann::json& value);

/// "identification.estimate" needs an identify job whose plant is k/(T s^α + 1) with
/// 0 < α < 2 (the start of the fit); "model.structure" needs the data to be long enough.
void RequireIdentifySectionsFit(const JobSpec& spec);

}  // namespace foid
