#include "core/simulation/signal_family.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/invalid_argument.h"
#include "core/sample_limit.h"
#include "core/simulation/binary_signal.h"
#include "core/simulation/input_realization.h"
#include "core/simulation/multisine.h"
#include "core/simulation/signal_statistics.h"

namespace foid {
namespace {

// L + N samples of the periodic signal: the period's last L samples, then N from its start.
std::vector<double> RepeatPeriod(const std::vector<double>& period, std::size_t lead_in,
                                 std::size_t samples) {
  const std::size_t p = period.size();
  const std::size_t start = (p - lead_in % p) % p;
  std::vector<double> out(lead_in + samples);
  for (std::size_t t = 0; t < out.size(); ++t) out[t] = period[(start + t) % p];
  return out;
}

void Summarize(RealizedSignal& signal) {
  const std::vector<double> measured(signal.deviation.begin() + static_cast<std::ptrdiff_t>(signal.lead_in),
                                     signal.deviation.end());
  signal.sample_power = MeanSquare(measured);
  signal.peak = PeakMagnitude(signal.deviation);
  signal.crest_factor = signal.sample_power > 0.0 ? signal.peak / std::sqrt(signal.sample_power) : 0.0;
}

// Scales v down so that max |v| = u_max, then clamps the few values rounding left above it.
void FitToBound(RealizedSignal& signal, double bound) {
  if (signal.peak <= bound) return;
  const double factor = bound / signal.peak;
  for (double& value : signal.deviation) value = std::clamp(value * factor, -bound, bound);
  signal.scale *= factor;
  Summarize(signal);
}

}  // namespace

RealizedSignal RealizeSignal(const std::vector<double>& c, std::size_t samples,
                             const SignalOptions& options) {
  Require(samples >= 1 && samples <= kMaxSignalSamples, "samples",
          "must be in 1..10^7 (got " + std::to_string(samples) + ")");
  if (options.amplitude_bound) {
    RequireFinite(*options.amplitude_bound, "signal.amplitude_bound");
    Require(*options.amplitude_bound > 0.0, "signal.amplitude_bound",
            "must be > 0 (got " + FormatValue(*options.amplitude_bound) + ")");
  }
  RequireFinite(options.offset, "signal.offset");
  RealizedSignal signal;
  signal.family = options.family;
  signal.offset = options.offset;
  signal.amplitude_bound = options.amplitude_bound;
  if (options.family == SignalFamily::kGaussian) {
    RealizedInput input = RealizeInput(c, samples, options.seed);
    signal.deviation = std::move(input.u);
    signal.filter = std::move(input.filter);
    signal.seed = options.seed;
  } else {
    const std::size_t period = options.period == 0 ? samples : options.period;
    Require(period <= samples, "signal.period",
            "must be at most the experiment's " + std::to_string(samples) + " samples (got " +
                std::to_string(period) + ")");
    Require(period >= 2 * c.size() - 1 || c.empty(), "signal.period",
            "must be at least 2m − 1 = " + std::to_string(2 * c.size() - 1) +
                " samples for a spectrum of m = " + std::to_string(c.size()) +
                " coefficients (got " + std::to_string(period) + ")");
    Require(options.lead_in <= kMaxSignalSamples - samples, "signal.lead_in",
            "the lead-in and the N samples together must be at most 10^7 (got " +
                std::to_string(options.lead_in) + " + " + std::to_string(samples) + ")");
    signal.period = period;
    signal.lead_in = options.lead_in;
    signal.periods = static_cast<double>(samples) / static_cast<double>(period);
    if (options.family == SignalFamily::kMultisine) {
      const Multisine multisine = DesignMultisine(c, period, options.crest_factor_iterations);
      signal.deviation = RepeatPeriod(multisine.period, options.lead_in, samples);
      signal.schroeder_crest_factor = multisine.schroeder_crest_factor;
      signal.iterations = multisine.iterations;
    } else {
      const BinarySequence binary = DesignBinarySequence(
          c, period, options.crest_factor_iterations, options.binary_iterations);
      const double level = std::sqrt(c[0]);
      signal.deviation = RepeatPeriod(binary.period, options.lead_in, samples);
      for (double& value : signal.deviation) value *= level;
      signal.spectral_mismatch = binary.spectral_mismatch;
      signal.iterations = binary.iterations;
      signal.schroeder_crest_factor = binary.schroeder_crest_factor;
    }
  }
  Summarize(signal);
  if (options.amplitude_bound) FitToBound(signal, *options.amplitude_bound);
  return signal;
}

RealizedSignal ScaleSignal(const RealizedSignal& signal, double factor) {
  RequireFinite(factor, "signal.scale");
  Require(factor > 0.0, "signal.scale", "must be > 0 (got " + FormatValue(factor) + ")");
  RealizedSignal scaled = signal;
  for (double& value : scaled.deviation) value *= factor;
  scaled.scale *= factor;
  Summarize(scaled);
  return scaled;
}

RealizedSignal TouchBound(const RealizedSignal& signal, double bound) {
  RequireFinite(bound, "signal.amplitude_bound");
  Require(bound > 0.0, "signal.amplitude_bound", "must be > 0 (got " + FormatValue(bound) + ")");
  Require(signal.peak > 0.0, "signal", "a signal that is zero everywhere cannot be scaled to a bound");
  RealizedSignal scaled = ScaleSignal(signal, bound / signal.peak);
  for (double& value : scaled.deviation) value = std::clamp(value, -bound, bound);
  Summarize(scaled);
  return scaled;
}

std::vector<double> PlayedSignal(const RealizedSignal& signal) {
  std::vector<double> u(signal.deviation.size());
  const double u0 = signal.offset;
  for (std::size_t t = 0; t < u.size(); ++t) {
    double value = u0 + signal.deviation[t];
    if (signal.amplitude_bound) {
      while (std::abs(value - u0) > *signal.amplitude_bound) value = std::nextafter(value, u0);
    }
    u[t] = value;
  }
  return u;
}

}  // namespace foid
