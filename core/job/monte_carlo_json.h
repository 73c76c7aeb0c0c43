#pragma once

#include <nlohmann/json.hpp>

#include "core/experiment/monte_carlo.h"

namespace foid {

/// One Monte-Carlo run as JSON, so that runs computed by different workers can be merged.
/// Doubles survive the round trip exactly (nlohmann writes the shortest exact form).
nlohmann::json ToJson(const MonteCarloRun& run);

/// Throws InvalidArgument naming the field for a malformed run.
MonteCarloRun MonteCarloRunFromJson(const nlohmann::json& document);

}  // namespace foid
