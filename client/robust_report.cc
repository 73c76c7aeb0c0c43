#include "client/robust_report.h"

#include <cstdio>
#include <string>

#include "client/number_text.h"

namespace foid::client {
namespace {

// "yes +0.0138 349.03" for one design at one scenario, or dashes when it has no spectrum.
std::string CheckCells(const std::optional<result::ApplicationCheck>& check) {
  char cell[80];
  if (!check) {
    std::snprintf(cell, sizeof cell, "%-4s %10s %12s", "-", "-", "-");
  } else {
    std::snprintf(cell, sizeof cell, "%-4s %+10.3g %12.6g", check->satisfied ? "yes" : "NO",
                  check->margin, check->power_needed);
  }
  return cell;
}

}  // namespace

void PrintRobustDesign(const result::Robust& robust, std::ostream& out) {
  out << "  robust design over " << robust.scenarios.size()
      << " scenarios of alpha (margin: the factor of information to spare, minus 1;\n"
      << "  power needed in (input units)^2):\n";
  char header[160];
  std::snprintf(header, sizeof header, "    %-8s | %-4s %10s %12s | %-4s %10s %12s\n", "alpha", "ok",
                "margin", "power needed", "ok", "margin", "power needed");
  out << "    " << std::string(8, ' ') << " | robust design" << std::string(15, ' ')
      << "| nominal design\n"
      << header;
  for (const result::RobustScenario& scenario : robust.scenarios) {
    char alpha[32];
    std::snprintf(alpha, sizeof alpha, "    %-8.6g", scenario.alpha);
    out << alpha << " | " << CheckCells(scenario.robust) << " | " << CheckCells(scenario.nominal)
        << "\n";
  }
  out << "  nominal power " << NumberText(robust.nominal_power)
      << " (input units)^2, robust power " << NumberText(robust.robust_power)
      << " (input units)^2, price of robustness " << NumberText(robust.price_of_robustness)
      << " (robust / nominal)\n";
  const result::RobustObjective& objective = robust.objective;
  if (objective.name != DesignObjective::kMinPower) {
    out << "  " << ToString(objective.name) << " objective: nominal "
        << NumberText(objective.nominal) << ", robust " << NumberText(objective.robust) << "\n";
  }
  if (robust.nominal_status != SdpStatus::kOptimal)
    out << "  nominal design: " << ToString(robust.nominal_status) << "\n";
}

}  // namespace foid::client
