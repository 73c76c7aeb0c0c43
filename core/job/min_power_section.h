#pragma once

// The fields of the "experiment" section that choose and set the minimum-power search
// (docs/reproduction.md, "minimum power by Monte-Carlo"): "mode", "probability",
// "relative_tolerance", "max_steps".

#include "core/job/job_spec.h"
#include "core/job/json_reader.h"

namespace foid {

/// Reads "mode" ("table", the default, or "min-power") and, for "min-power", the search's
/// settings, checking them against the design section already read: the search needs the
/// least-costly design (design.objective "min-power", hence an application set) and sets the
/// power itself (no experiment.power_bounds, design.power_bound or design.spectrum_bound).
/// Throws InvalidArgument naming the field and the rule.
void ReadMinPowerFields(JsonObjectReader& experiment, JobSpec& spec);

}  // namespace foid
