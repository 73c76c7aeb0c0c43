#pragma once

#include <ostream>

#include "core/job/campaign_result.h"

namespace foid::client {

/// The text of a campaign job's result (result.rounds, result.totals): one row per round with
/// the point it designed at, its power, the estimate ± standard deviation and the application
/// check, then the totals.
void PrintCampaign(const CampaignResult& campaign, std::ostream& out);

}  // namespace foid::client
