#include "client/campaign_report.h"

#include <cstdio>
#include <optional>
#include <string>

#include "client/counted_noun.h"
#include "client/number_text.h"

namespace foid::client {
namespace {

std::string Short(double value) { return NumberText(value, "%.4g"); }

// "0.8012 ± 0.0123"
std::string WithDeviation(double value, double deviation) {
  return Short(value) + " ± " + NumberText(deviation, "%.2g");
}

}  // namespace

void PrintCampaign(const CampaignResult& campaign, std::ostream& out) {
  const result::CampaignTotals& totals = campaign.totals;
  out << "Campaign: " << CountedNoun(totals.rounds, "round") << ", " << totals.stopped << "\n";
  out << "  round  designed at (k, T s, α)   design power  played power  samples"
         "   k                T (s)            α                Θapp   margin\n";
  for (const result::CampaignRound& round : campaign.rounds) {
    const result::FractionalParameters& at = round.design_point;
    const result::FractionalParameters& estimate = round.estimate;
    const result::FractionalParameters& deviation = round.standard_deviation;
    char line[320];
    std::snprintf(line, sizeof line, "  %5d  %-8s %-7s %-7s  %12s  %12s  %7lld   %-16s %-16s %-16s %-5s  %s\n",
                  round.round, Short(at.gain).c_str(), Short(at.time_constant).c_str(),
                  Short(at.alpha).c_str(), Short(round.design_power).c_str(),
                  Short(round.sample_power).c_str(), static_cast<long long>(round.samples),
                  WithDeviation(estimate.gain, deviation.gain).c_str(),
                  WithDeviation(estimate.time_constant, deviation.time_constant).c_str(),
                  WithDeviation(estimate.alpha, deviation.alpha).c_str(),
                  round.application.satisfied ? "met" : "not",
                  Short(round.application.margin).c_str());
    out << line;
  }
  out << "  powers in (input units)^2; total " << totals.samples << " samples, energy "
      << NumberText(totals.energy) << " (input units)^2·samples, mean power "
      << NumberText(totals.mean_power) << " (input units)^2, requirement "
      << (totals.satisfied ? "met" : "not met") << "\n";
  if (const std::optional<result::CampaignNextRound>& next = campaign.next) {
    out << "  next: round " << next->round << ", designed at (" << Short(next->design_point.gain) << ", "
        << Short(next->design_point.time_constant) << " s, " << Short(next->design_point.alpha)
        << "), design power " << Short(next->design_power) << " (input units)^2, "
        << (next->signal.u ? next->signal.u->size() : 0)
        << " samples to play (result.next.signal.u; `foid campaign` writes them as CSV)\n";
  }
}

}  // namespace foid::client
