#include "core/job/identify_data.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <optional>

namespace foid {
namespace {

// examples/simulate_alpha_0.9.json's data (N = 500, white input) have an offset of 0.017
// standard deviations; the same data with 5 added to y have 0.89 (docs/methods.md "Measured
// data").
constexpr double kOffsetShareOfDeviation = 0.25;

struct MeanAndDeviation {
  double mean = 0.0;
  double standard_deviation = 0.0;
};

MeanAndDeviation MeanAndDeviationOf(const std::vector<double>& signal) {
  const double n = static_cast<double>(signal.size());
  const double mean = std::accumulate(signal.begin(), signal.end(), 0.0) / n;
  double squares = 0.0;
  for (const double value : signal) squares += (value - mean) * (value - mean);
  return {mean, std::sqrt(squares / n)};
}

// Four digits: a warning's numbers are read, not copied.
std::string Short(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

result::Trend RemovedTrendResult(const RemovedTrend& removed, double sampling_period_s) {
  return {removed.offset, removed.slope_per_sample / sampling_period_s};
}

// G(0) of the plant: the order-0 coefficients' ratio (nullopt for a plant with a pole at 0).
std::optional<double> PlantDcGain(const FractionalTransferFunction& plant) {
  const auto constant = [](const std::vector<FractionalTerm>& terms) {
    double sum = 0.0;
    for (const FractionalTerm& term : terms)
      if (term.order == 0.0) sum += term.coefficient;
    return sum;
  };
  const double denominator = constant(plant.denominator);
  if (denominator == 0.0) return std::nullopt;
  return constant(plant.numerator) / denominator;
}

}  // namespace

std::vector<std::string> IdentifyDataWarnings(const JobSpec& spec) {
  std::vector<std::string> warnings;
  const MeanAndDeviation y = MeanAndDeviationOf(spec.data_y);
  // What the input's mean explains through the plant's DC gain is no offset (a step test);
  // a structure-only job has no plant, so there all of the output's mean counts.
  const std::optional<double> gain = spec.structure ? std::optional<double>(0.0) : PlantDcGain(spec.plant);
  const double u_mean = MeanAndDeviationOf(spec.data_u).mean;
  const double offset = gain ? y.mean - *gain * u_mean : 0.0;
  if (spec.data_preprocessing == DataPreprocessing::kNone && gain &&
      std::abs(offset) > kOffsetShareOfDeviation * y.standard_deviation) {
    const std::string whose =
        spec.structure ? "the output's mean"
                       : "the output's mean " + Short(y.mean) + " less the plant's DC gain " +
                             Short(*gain) + " times the input's mean " + Short(u_mean);
    warnings.push_back(
        "data.y: an offset of " + Short(offset) + " (" + whose +
        ") exceeds a quarter of the output's standard deviation " + Short(y.standard_deviation) +
        ", and identification.preprocess is \"none\": the offset is fitted as the plant's "
        "response; give \"remove-means\" or \"remove-trends\" if the data were taken about an "
        "operating point");
  }
  const double nyquist_rad_s = std::numbers::pi / spec.sampling_period_s;
  if (!spec.structure && nyquist_rad_s < spec.model_ora.band_low_rad_s) {
    warnings.push_back("sampling_time: the Nyquist frequency pi/Ts = " + Short(nyquist_rad_s) +
                       " rad/s lies below model_ora's band [" + Short(spec.model_ora.band_low_rad_s) +
                       ", " + Short(spec.model_ora.band_high_rad_s) +
                       "] rad/s: the data cannot show the dynamics the ORA approximates "
                       "(a sampling_time below " +
                       Short(std::numbers::pi / spec.model_ora.band_low_rad_s) + " s would)");
  }
  return warnings;
}

result::Preprocess PreprocessIdentifyData(JobSpec& spec) {
  result::Preprocess out{ToString(spec.data_preprocessing), std::nullopt, std::nullopt};
  if (spec.data_preprocessing == DataPreprocessing::kNone) return out;
  PreprocessedSignal u = PreprocessSignal(spec.data_u, spec.data_preprocessing);
  PreprocessedSignal y = PreprocessSignal(spec.data_y, spec.data_preprocessing);
  out.u = RemovedTrendResult(u.removed, spec.sampling_period_s);
  out.y = RemovedTrendResult(y.removed, spec.sampling_period_s);
  spec.data_u = std::move(u.values);
  spec.data_y = std::move(y.values);
  return out;
}

}  // namespace foid
