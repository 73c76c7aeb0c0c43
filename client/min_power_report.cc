#include "client/min_power_report.h"

#include <cstdio>
#include <string>

#include "client/counted_noun.h"
#include "client/number_text.h"

namespace foid::client {

void PrintMinPower(const result::MonteCarlo& monte_carlo, std::ostream& out) {
  const result::MinPower& search = *monte_carlo.min_power;
  out << "Minimum power by Monte-Carlo: " << CountedNoun(search.runs, "run") << " per power level"
      << " (seed " << monte_carlo.seed << "), simulated plant with "
      << CountedNoun(monte_carlo.plant_states, "state") << "\n";
  out << "  asymptotic (least-costly SDP) power P*  " << NumberText(search.asymptotic_power)
      << " (input units)^2\n";
  if (search.found) {
    // Absent parts print as "-": no interval without runs, no step below the grid's first.
    const std::optional<result::ConfidenceInterval>& interval = search.confidence_interval;
    const std::optional<result::MinPowerStep>& below = search.below;
    out << "  Monte-Carlo power                       " << NumberText(search.monte_carlo_power)
        << " (input units)^2, ratio " << NumberText(search.ratio, "%.4g") << " x P*\n";
    out << "  inside Θapp at that power               " << PercentText(search.inside_fraction)
        << " (required " << PercentText(search.probability) << "; 95 % Wilson interval "
        << PercentText(interval ? std::optional(interval->low) : std::nullopt) << " to "
        << PercentText(interval ? std::optional(interval->high) : std::nullopt) << ")\n";
    out << "  one grid step lower                     "
        << NumberText(below ? std::optional(below->power) : std::nullopt)
        << " (input units)^2, inside Θapp "
        << PercentText(below ? std::optional(below->inside_fraction) : std::nullopt) << "\n";
  } else {
    out << "  not found: " << search.message << "\n";
  }
  out << "  power levels in the order evaluated:\n";
  out << "      power ((input units)^2)   s = power/P*   inside Θapp   failed runs\n";
  for (const result::MinPowerStep& step : search.steps) {
    char line[128];
    std::snprintf(line, sizeof line, "  %26s %14s %13s %13d\n", NumberText(step.power).c_str(),
                  NumberText(step.scale, "%.4g").c_str(), PercentText(step.inside_fraction).c_str(),
                  step.failed_runs);
    out << line;
  }
}

}  // namespace foid::client
