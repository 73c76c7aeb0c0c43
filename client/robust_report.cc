#include "client/robust_report.h"

#include <cstdio>
#include <string>

namespace foid::client {
namespace {

using nlohmann::json;

// "yes +0.0138 349.03" for one design at one scenario, or dashes when it has no spectrum.
std::string CheckCells(const json& check) {
  char cell[80];
  if (check.is_null() || !check.contains("margin")) {
    std::snprintf(cell, sizeof cell, "%-4s %10s %12s", "-", "-", "-");
  } else {
    std::snprintf(cell, sizeof cell, "%-4s %+10.3g %12.6g",
                  check["satisfied"].get<bool>() ? "yes" : "NO", check["margin"].get<double>(),
                  check["power_needed"].get<double>());
  }
  return cell;
}

std::string Value(const json& value) {
  if (value.is_null()) return "-";
  char cell[32];
  std::snprintf(cell, sizeof cell, "%.6g", value.get<double>());
  return cell;
}

}  // namespace

void PrintRobustDesign(const json& robust, std::ostream& out) {
  out << "  robust design over " << robust["scenarios"].size()
      << " scenarios of alpha (margin: the factor of information to spare, minus 1;\n"
      << "  power needed in (input units)^2):\n";
  char header[160];
  std::snprintf(header, sizeof header, "    %-8s | %-4s %10s %12s | %-4s %10s %12s\n", "alpha", "ok",
                "margin", "power needed", "ok", "margin", "power needed");
  out << "    " << std::string(8, ' ') << " | robust design" << std::string(15, ' ')
      << "| nominal design\n"
      << header;
  for (const json& scenario : robust["scenarios"]) {
    char alpha[32];
    std::snprintf(alpha, sizeof alpha, "    %-8.6g", scenario["alpha"].get<double>());
    out << alpha << " | " << CheckCells(scenario) << " | " << CheckCells(scenario["nominal"])
        << "\n";
  }
  out << "  nominal power " << Value(robust["nominal_power"]) << " (input units)^2, robust power "
      << Value(robust["robust_power"]) << " (input units)^2, price of robustness "
      << Value(robust["price_of_robustness"]) << " (robust / nominal)\n";
  const json& objective = robust["objective"];
  if (objective["name"].get<std::string>() != "min-power") {
    out << "  " << objective["name"].get<std::string>() << " objective: nominal "
        << Value(objective["nominal"]) << ", robust " << Value(objective["robust"]) << "\n";
  }
  if (robust["nominal_status"].get<std::string>() != "optimal")
    out << "  nominal design: " << robust["nominal_status"].get<std::string>() << "\n";
}

}  // namespace foid::client
