#include "client/signal_report.h"

#include <string>

#include "client/number_text.h"

namespace foid::client {
namespace {

// "how it was made": the Gaussian's seed, or the periodic signal's period and lead-in.
std::string Making(const result::Signal& signal) {
  if (signal.type == SignalFamily::kGaussian)
    return "gaussian, seed " + std::to_string(signal.gaussian ? signal.gaussian->seed : 1);
  const result::PeriodicSignal periodic = signal.periodic.value_or(result::PeriodicSignal{});
  std::string text = std::string(ToString(signal.type)) + ", period " +
                     std::to_string(periodic.period) + " samples";
  if (periodic.lead_in > 0) text += " after a lead-in of " + std::to_string(periodic.lead_in);
  return text;
}

}  // namespace

void PrintSignalSummary(const result::Signal& signal, std::ostream& out) {
  const std::size_t played = signal.u ? signal.u->size() : 0;
  out << "  realized signal (" << Making(signal) << ", " << played << " samples played): power "
      << NumberText(signal.sample_power) << " (input units)^2, peak |u - u0| "
      << NumberText(signal.peak) << " (max instantaneous power "
      << NumberText(signal.max_instantaneous_power) << " (input units)^2), crest factor "
      << NumberText(signal.crest_factor, "%.3f") << "\n";
  if (signal.amplitude_bound) {
    out << "  amplitude bound |u - u0| <= " << NumberText(*signal.amplitude_bound)
        << " around u0 = " << NumberText(signal.offset) << " (scale " << NumberText(signal.scale)
        << " of the spectrum's signal)\n";
  }
  if (signal.periodic && signal.periodic->spectral_mismatch) {
    out << "  binary spectrum misfit " << NumberText(*signal.periodic->spectral_mismatch, "%.3f")
        << " (relative, normalized periodograms)\n";
  }
  if (signal.cost) {
    out << "  information kept " << NumberText(100.0 * signal.cost->information.kept, "%.1f")
        << " % of the design (smallest eigenvalue of M_realized against M_designed)";
    if (const std::optional<result::Application>& application = signal.cost->application) {
      out << "; with it the application set is "
          << (application->check.satisfied ? "met" : "NOT met") << " (margin "
          << NumberText(application->check.margin, "%.3g") << ")";
    }
    out << "\n";
  }
}

}  // namespace foid::client
