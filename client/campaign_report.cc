#include "client/campaign_report.h"

#include <cstdio>
#include <string>

#include "client/counted_noun.h"

namespace foid::client {
namespace {

using nlohmann::json;

std::string Number(const json& value, const char* format = "%.4g") {
  if (!value.is_number()) return "-";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, format, value.get<double>());
  return buffer;
}

// "0.8012 ± 0.0123"
std::string WithDeviation(const json& value, const json& deviation) {
  return Number(value) + " ± " + Number(deviation, "%.2g");
}

}  // namespace

void PrintCampaign(const json& body, std::ostream& out) {
  const json& totals = body["totals"];
  out << "Campaign: " << CountedNoun(totals["rounds"].get<int>(), "round") << ", "
      << totals["stopped"].get<std::string>() << "\n";
  out << "  round  designed at (k, T s, α)   design power  played power  samples"
         "   k                T (s)            α                Θapp   margin\n";
  for (const json& round : body["rounds"]) {
    const json& at = round["design_point"];
    const json& estimate = round["estimate"];
    const json& deviation = round["standard_deviation"];
    char line[320];
    std::snprintf(line, sizeof line, "  %5d  %-8s %-7s %-7s  %12s  %12s  %7lld   %-16s %-16s %-16s %-5s  %s\n",
                  round["round"].get<int>(), Number(at["gain"]).c_str(),
                  Number(at["time_constant"]).c_str(), Number(at["alpha"]).c_str(),
                  Number(round["design_power"]).c_str(), Number(round["sample_power"]).c_str(),
                  static_cast<long long>(round["samples"].get<std::int64_t>()),
                  WithDeviation(estimate["gain"], deviation["gain"]).c_str(),
                  WithDeviation(estimate["time_constant"], deviation["time_constant"]).c_str(),
                  WithDeviation(estimate["alpha"], deviation["alpha"]).c_str(),
                  round["application"]["satisfied"].get<bool>() ? "met" : "not",
                  Number(round["application"]["margin"]).c_str());
    out << line;
  }
  out << "  powers in (input units)^2; total " << totals["samples"].get<std::int64_t>()
      << " samples, energy " << Number(totals["energy"], "%.6g") << " (input units)^2·samples, mean power "
      << Number(totals["mean_power"], "%.6g") << " (input units)^2, requirement "
      << (totals["satisfied"].get<bool>() ? "met" : "not met") << "\n";
}

}  // namespace foid::client
