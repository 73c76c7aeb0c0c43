#pragma once

#include <ostream>

#include "core/job/experiment_result.h"

namespace foid::client {

/// The text of an experiment in mode "min-power" (result.monte_carlo.min_power): the
/// asymptotic and the Monte-Carlo answers in (input units)², their ratio, the share inside
/// Θapp with its interval, and every power level the search evaluated.
void PrintMinPower(const result::MonteCarlo& monte_carlo, std::ostream& out);

}  // namespace foid::client
