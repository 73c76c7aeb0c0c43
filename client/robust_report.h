#pragma once

#include <ostream>

#include "core/job/design_result.h"

namespace foid::client {

/// The scenario table of a robust design (result.robust, core/job/robust_jobs.h): each α
/// with the robust design's margin and power needed, beside the nominal design's, then the
/// powers and the price of robustness. Powers in (input units)², margins dimensionless.
void PrintRobustDesign(const result::Robust& robust, std::ostream& out);

}  // namespace foid::client
