#pragma once

#include <ostream>

#include <nlohmann/json.hpp>

namespace foid::client {

/// The scenario table of a robust design (result.robust, core/job/robust_jobs.h): each α
/// with the robust design's margin and power needed, beside the nominal design's, then the
/// powers and the price of robustness. Powers in (input units)², margins dimensionless.
void PrintRobustDesign(const nlohmann::json& robust, std::ostream& out);

}  // namespace foid::client
