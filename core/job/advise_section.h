#pragma once

// The "advise" section of an advise job (for ParseJobSpec, core/job/job_spec.cc):
//   "advise": {"max_pairs": 1 … 20, "input_power": > 0 (no design only)}
// and the rule on an advise job's plant_ora (it becomes the advisor's reference).

#include "core/job/job_spec.h"
#include "core/job/json_reader.h"

namespace foid {

/// Reads the section into spec.advise; spec.advise.has_design must already be set.
/// Throws InvalidArgument naming "advise.max_pairs" or "advise.input_power" and the rule.
void ReadAdviseSection(JsonObjectReader advise, JobSpec& spec);

/// An advise job's explicit plant_ora (call only when the spec gives one) must be finer than every candidate (IsFinerReference,
/// core/design/ora_advisor.h): otherwise InvalidArgument on "plant_ora".
void RequireFinerReference(const JobSpec& spec);

}  // namespace foid
