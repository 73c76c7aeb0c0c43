#pragma once

#include <optional>
#include <utility>
#include <vector>

namespace foid {

/// "design.robust" of a job spec (docs/reproduction.md, "robust design over α"): the fractional
/// orders α_i the design must also serve, listed or as an interval with K evenly spaced scenarios
/// (ends included). The interval is kept as given and expanded only after its K passed the work
/// bound (job_work_bounds.cc), so a hostile K never allocates.
struct RobustSpec {
  std::vector<double> alpha;                              ///< "alpha"
  std::optional<std::pair<double, double>> interval;      ///< "alpha_interval"
  long long scenarios = 0;                                ///< "scenarios", with the interval
};

/// Upper bound on a robust design's scenarios: each adds one LMI block and one model.
inline constexpr long long kMaximumRobustScenarios = 16;

/// The scenarios' α, in order: `alpha`, or lo + (hi − lo) i/(K − 1) for i = 0 … K−1, rounded
/// to 12 decimals (so [0.85, 0.95] in 3 gives 0.9, not 0.8999999999999999).
std::vector<double> RobustAlphas(const RobustSpec& robust);

}  // namespace foid
