#include "client/advice_report.h"

#include <cstdio>
#include <string>

#include "client/counted_noun.h"
#include "client/number_text.h"

namespace foid::client {
namespace {

std::string Band(const std::vector<double>& band) {
  if (band.size() != 2) return "[]";
  return "[" + NumberText(band[0], "%.3g") + ", " + NumberText(band[1], "%.3g") + "]";
}

std::string Row(const result::OraCandidate& row) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "  %5d  %-20s  %6d  %3d  %10.3e  %10.3e  %9.3g  %s",
                row.ora.pairs, Band(row.ora.band).c_str(), row.states, row.parameters,
                row.bias_power, row.error_power, row.ratio, row.meets ? "yes" : "no");
  return buffer;
}

}  // namespace

void PrintAdvice(const result::Advice& advice, std::ostream& out) {
  const result::AdviceInput& input = advice.input;
  const result::AdviceReference& reference = advice.reference;
  out << "ORA advice: bias power b² = (1/2π)∫|G_ref − G_p|² Φu dω against the identification "
         "error λ n / N, both in (output units)²\n";
  out << "  input: " << (input.source == "design" ? "the designed spectrum" : "white")
      << ", power " << NumberText(input.power, "%.4g") << " (input units)², "
      << input.fir_length << " FIR coefficients; λ = "
      << NumberText(advice.noise_variance, "%.4g") << " (output units)², N = " << advice.samples
      << "\n";
  out << "  reference G_ref: " << reference.ora.pairs << " pairs on " << Band(reference.ora.band)
      << " rad/s (" << reference.source << "); a coarser reference moves b² by "
      << NumberText(reference.change, "%.2g") << " (output units)²\n";
  out << "  data band " << Band(advice.data_band) << " rad/s; quadrature "
      << advice.quadrature.grid_points << " points, error ≤ "
      << NumberText(advice.quadrature.max_error, "%.2g") << " (output units)²\n";
  out << "  pairs  band (rad/s)          states    n     bias b²   λ n / N      ratio  meets\n";
  for (std::size_t i = 0; i < advice.candidates.size(); ++i) {
    out << Row(advice.candidates[i]);
    if (advice.chosen && static_cast<std::size_t>(*advice.chosen) == i) out << "  <- chosen";
    out << "\n";
  }
  out << "  model_ora (the spec's):\n" << Row(advice.model_ora) << "\n";
  if (!advice.chosen || !advice.choice) {
    out << "  choice: none meets the criterion\n";
  } else {
    const result::OraCandidate& choice = *advice.choice;
    out << "  choice: " << CountedNoun(choice.ora.pairs, "pair") << " on " << Band(choice.ora.band)
        << " rad/s (" << CountedNoun(choice.states, "state") << ")\n";
  }
  for (const std::string& warning : advice.warnings) out << "  warning: " << warning << "\n";
}

}  // namespace foid::client
