#pragma once

#include <ostream>

#include <nlohmann/json.hpp>

namespace foid::client {

/// The text of a campaign job's result (result.rounds, result.totals): one row per round with
/// the point it designed at, its power, the estimate ± standard deviation and the application
/// check, then the totals.
void PrintCampaign(const nlohmann::json& body, std::ostream& out);

}  // namespace foid::client
