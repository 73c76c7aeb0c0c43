#include "core/design/ora_advisor.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "core/design/output_error_power.h"
#include "core/invalid_argument.h"
#include "core/model/continuous_model.h"
#include "core/model/zero_order_hold.h"

namespace foid {
namespace {

using Response = std::vector<std::complex<double>>;

OraOptions WidenedDataBand(double sampling_period_s, std::int64_t samples, double decades, int pairs) {
  OraOptions ora;
  const double spread = std::pow(10.0, decades / 2.0);
  ora.band_low_rad_s = 2.0 * std::numbers::pi / (static_cast<double>(samples) * sampling_period_s) / spread;
  ora.band_high_rad_s = std::numbers::pi / sampling_period_s * spread;
  ora.pairs = pairs;
  return ora;
}

struct ModelOnGrid {
  int states = 0;
  int parameters = 0;
  Response response;
};

ModelOnGrid Evaluate(const OraAdviceProblem& problem, const OraOptions& ora,
                     const std::vector<double>& omega) {
  const ContinuousModel continuous = ApproximateFractionalPlant(problem.plant, ora);
  const StateSpace discrete = DiscretizeZeroOrderHold(continuous.state_space, problem.sampling_period_s);
  const DiscreteOeModel oe = OeModelFromStateSpace(discrete);
  ModelOnGrid out;
  out.states = discrete.states();
  out.parameters = problem.free == AdvisedFree::kNumerator     ? oe.numerator_terms()
                   : problem.free == AdvisedFree::kDenominator ? oe.denominator_order()
                                                               : oe.parameters();
  out.response = DiscreteFrequencyResponse(discrete, omega);
  return out;
}

// The grid, Φu on it and the reference's response: shared by every candidate.
struct Baseline {
  FrequencyGrid grid;
  std::vector<double> spectrum;
  Response reference;
};

OraCandidate Compare(const OraAdviceProblem& problem, const OraOptions& ora, const Baseline& base) {
  const ModelOnGrid model = Evaluate(problem, ora, base.grid.omega);
  const OutputErrorPower bias =
      IntegrateOutputErrorOnGrid(base.grid, base.reference, model.response, base.spectrum);
  OraCandidate out;
  out.ora = ora;
  out.states = model.states;
  out.parameters = model.parameters;
  out.bias_power = bias.power;
  out.quadrature_error = bias.error_estimate;
  out.error_power = problem.noise_variance * model.parameters / static_cast<double>(problem.samples);
  out.ratio = out.bias_power / out.error_power;
  return out;
}

std::string Scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", value);
  return text;
}

std::string BandText(const OraOptions& ora) {
  return "[" + Scientific(ora.band_low_rad_s) + ", " + Scientific(ora.band_high_rad_s) + "] rad/s";
}

void Validate(const OraAdviceProblem& problem) {
  Require(problem.noise_variance > 0.0 && std::isfinite(problem.noise_variance), "noise_variance",
          "must be > 0 for the advisor (it sets the identification error λ n / N)");
  Require(problem.samples >= 1, "samples", "must be at least 1");
  Require(problem.max_pairs >= 1 && problem.max_pairs <= 50, "advise.max_pairs",
          "must be an integer from 1 to 50");
  Require(!problem.spectrum.empty() && problem.spectrum[0] > 0.0, "design.spectrum",
          "the input spectrum must have power c_0 > 0");
  for (const double c : problem.spectrum)
    Require(std::isfinite(c), "design.spectrum", "must be finite");
}

}  // namespace

std::vector<OraOptions> CandidateBands(const OraOptions& model_ora, double sampling_period_s,
                                       std::int64_t samples) {
  std::vector<OraOptions> bands{model_ora};
  for (const double decades : {1.0, 2.0, 3.0}) {
    OraOptions band = model_ora;
    const OraOptions widened = WidenedDataBand(sampling_period_s, samples, decades, model_ora.pairs);
    band.band_low_rad_s = widened.band_low_rad_s;
    band.band_high_rad_s = widened.band_high_rad_s;
    bands.push_back(band);
  }
  return bands;
}

OraOptions DefaultReferenceOra(double sampling_period_s, std::int64_t samples) {
  return WidenedDataBand(sampling_period_s, samples, 5.0, kDefaultReferencePairs);
}

bool IsFinerReference(const OraOptions& ora, const OraOptions& model_ora, double sampling_period_s,
                      std::int64_t samples, int max_pairs) {
  if (ora.pairs <= max_pairs) return false;
  for (const OraOptions& band : CandidateBands(model_ora, sampling_period_s, samples)) {
    if (ora.band_low_rad_s > band.band_low_rad_s || ora.band_high_rad_s < band.band_high_rad_s)
      return false;
  }
  return true;
}

OraAdvice AdviseOra(const OraAdviceProblem& problem) {
  Validate(problem);
  OraAdvice advice;
  advice.reference_from_spec = problem.reference.has_value();
  advice.reference = problem.reference.value_or(DefaultReferenceOra(problem.sampling_period_s, problem.samples));
  const OraOptions data = WidenedDataBand(problem.sampling_period_s, problem.samples, 0.0, 1);
  advice.data_band_low_rad_s = data.band_low_rad_s;
  advice.data_band_high_rad_s = data.band_high_rad_s;
  const std::vector<OraOptions> bands =
      CandidateBands(problem.model_ora, problem.sampling_period_s, problem.samples);
  // The grid must resolve the lowest corner of any model compared (band edges in rad/sample).
  double lowest = std::min(advice.reference.band_low_rad_s, problem.model_ora.band_low_rad_s);
  for (const OraOptions& band : bands) lowest = std::min(lowest, band.band_low_rad_s);
  Baseline base;
  base.grid = MakeFrequencyGrid(std::min(lowest * problem.sampling_period_s, 0.1),
                                static_cast<int>(problem.spectrum.size()));
  advice.grid_points = static_cast<int>(base.grid.omega.size());
  base.spectrum = SpectrumOnGrid(base.grid, problem.spectrum);
  base.reference = Evaluate(problem, advice.reference, base.grid.omega).response;

  OraOptions coarser = WidenedDataBand(problem.sampling_period_s, problem.samples, 4.0, 40);
  coarser.method = advice.reference.method;
  advice.reference_change = Compare(problem, coarser, base).bias_power;

  for (const OraOptions& band : bands) {
    for (int pairs = 1; pairs <= problem.max_pairs; ++pairs) {
      OraOptions ora = band;
      ora.pairs = pairs;
      advice.candidates.push_back(Compare(problem, ora, base));
    }
  }
  for (std::size_t i = 0; i < advice.candidates.size(); ++i) {
    const OraCandidate& candidate = advice.candidates[i];
    if (candidate.ratio > 1.0) continue;
    if (!advice.chosen) { advice.chosen = i; continue; }
    const OraCandidate& best = advice.candidates[*advice.chosen];
    const double width = candidate.ora.band_high_rad_s / candidate.ora.band_low_rad_s;
    const double best_width = best.ora.band_high_rad_s / best.ora.band_low_rad_s;
    if (candidate.states < best.states || (candidate.states == best.states && width < best_width))
      advice.chosen = i;
  }

  advice.model_ora = Compare(problem, problem.model_ora, base);
  const OraCandidate& own = advice.model_ora;
  if (own.ratio > 1.0) {
    std::string text = "model_ora: " + std::to_string(own.ora.pairs) +
                       (own.ora.pairs == 1 ? " pair on " : " pairs on ") + BandText(own.ora) +
                       ": bias power " + Scientific(own.bias_power) +
                       " (output units)² is above the identification error " +
                       Scientific(own.error_power) + " (output units)² (ratio " +
                       Scientific(own.ratio) + ")";
    if (advice.chosen) {
      const OraCandidate& chosen = advice.candidates[*advice.chosen];
      text += ": use ≥ " + std::to_string(chosen.ora.pairs) + (chosen.ora.pairs == 1 ? " pair on " : " pairs on ") + BandText(chosen.ora);
    }
    advice.warnings.push_back(text);
  }
  if (!advice.chosen) {
    advice.warnings.push_back("no candidate up to " + std::to_string(problem.max_pairs) +
                              " pairs meets bias power ≤ λ n / N: raise advise.max_pairs, or "
                              "the identification error (fewer samples) is below what an ORA model reaches");
  }
  return advice;
}

}  // namespace foid
