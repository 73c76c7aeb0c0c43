#include "core/model/ora.h"

#include <cmath>

#include "core/invalid_argument.h"
#include "core/invariant.h"

namespace foid {
namespace {

// (s + zero)/(s + pole) = 1 + (zero − pole)/(s + pole): one state, D = 1.
StateSpace FirstOrderSection(double zero_corner_rad_s, double pole_corner_rad_s) {
  StateSpace section;
  section.a = Eigen::MatrixXd::Constant(1, 1, -pole_corner_rad_s);
  section.b = Eigen::VectorXd::Ones(1);
  section.c = Eigen::RowVectorXd::Constant(1, zero_corner_rad_s - pole_corner_rad_s);
  section.d = 1.0;
  return section;
}

// Xue's factor (d s² + b ω_h s) / (d(1−γ) s² + b ω_h s + d γ), in controllable form after
// dividing by the leading coefficient d(1−γ). Two states whose scale is ω_h: harmless.
StateSpace XueCorrectionFactor(double fractional_power, const OraOptions& options) {
  const double b = options.refined_b;
  const double d = options.refined_d;
  const double leading = d * (1.0 - fractional_power);
  const double den1 = b * options.band_high_rad_s / leading;
  const double den0 = d * fractional_power / leading;
  const double num2 = d / leading;
  const double num1 = b * options.band_high_rad_s / leading;
  // (num2 s² + num1 s)/(s² + den1 s + den0) = num2 + ((num1 − num2 den1) s − num2 den0)/(…)
  StateSpace factor;
  factor.a.resize(2, 2);
  factor.a << 0.0, 1.0, -den0, -den1;
  factor.b = Eigen::Vector2d(0.0, 1.0);
  factor.c.resize(2);
  factor.c << -num2 * den0, num1 - num2 * den1;
  factor.d = num2;
  return factor;
}

}  // namespace

void ValidateOraOptions(const OraOptions& options, const std::string& field) {
  RequireFinite(options.band_low_rad_s, field + ".band[0]");
  RequireFinite(options.band_high_rad_s, field + ".band[1]");
  Require(options.band_low_rad_s > 0.0, field + ".band[0]",
          "the lower band edge must be > 0 rad/s (got " + FormatValue(options.band_low_rad_s) +
              ")");
  Require(options.band_low_rad_s < options.band_high_rad_s, field + ".band",
          "the lower band edge must be below the upper one (got [" +
              FormatValue(options.band_low_rad_s) + ", " + FormatValue(options.band_high_rad_s) +
              "] rad/s)");
  Require(options.pairs >= 1 && options.pairs <= 50, field + ".pairs",
          "must be an integer from 1 to 50 (got " + std::to_string(options.pairs) + ")");
  if (options.method == OraMethod::kRefinedOustaloup) {
    RequireFinite(options.refined_b, field + ".refined_b");
    RequireFinite(options.refined_d, field + ".refined_d");
    Require(options.refined_b > 0.0, field + ".refined_b", "must be > 0");
    Require(options.refined_d > 0.0, field + ".refined_d", "must be > 0");
  }
}

OustaloupFilter OustaloupCorners(double fractional_power, int pairs, double band_low_rad_s,
                                 double band_high_rad_s) {
  const double ratio = band_high_rad_s / band_low_rad_s;
  OustaloupFilter filter;
  filter.zero_corners_rad_s.reserve(pairs);
  filter.pole_corners_rad_s.reserve(pairs);
  for (int i = 1; i <= pairs; ++i) {
    filter.zero_corners_rad_s.push_back(
        band_low_rad_s * std::pow(ratio, (2.0 * i - 1.0 - fractional_power) / (2.0 * pairs)));
    filter.pole_corners_rad_s.push_back(
        band_low_rad_s * std::pow(ratio, (2.0 * i - 1.0 + fractional_power) / (2.0 * pairs)));
  }
  filter.gain = std::pow(band_high_rad_s, fractional_power);
  return filter;
}

StateSpace FractionalPowerApproximation(double fractional_power, const OraOptions& options) {
  FOID_INVARIANT(fractional_power > 0.0 && fractional_power < 1.0);  // the caller splits α
  const OustaloupFilter filter = OustaloupCorners(fractional_power, options.pairs,
                                                  options.band_low_rad_s,
                                                  options.band_high_rad_s);
  StateSpace cascade = StaticGain(filter.gain);
  for (int i = 0; i < options.pairs; ++i) {
    cascade = Series(cascade, FirstOrderSection(filter.zero_corners_rad_s[i],
                                                filter.pole_corners_rad_s[i]));
  }
  if (options.method == OraMethod::kRefinedOustaloup) {
    // Xue's published gain (d ω_h / b)^γ leaves a constant (d/b)^γ error across the band
    // (0.82 dB at γ = 0.9 with b = 10, d = 9, measured); normalizing the gain so that the
    // filter is exact at the band's geometric centre removes it.
    cascade = Series(cascade, XueCorrectionFactor(fractional_power, options));
    const double centre_rad_s = std::sqrt(options.band_low_rad_s * options.band_high_rad_s);
    cascade = Scaled(cascade, std::pow(centre_rad_s, fractional_power) /
                                  std::abs(cascade.FrequencyResponse(centre_rad_s)));
  }
  return cascade;
}

StateSpace IntegratorChain(int count) {
  StateSpace chain;
  chain.a = Eigen::MatrixXd::Zero(count, count);
  for (int i = 1; i < count; ++i) chain.a(i, i - 1) = 1.0;
  chain.b = Eigen::VectorXd::Zero(count);
  chain.c = Eigen::RowVectorXd::Zero(count);
  if (count == 0) {
    chain.d = 1.0;
    return chain;
  }
  chain.b(0) = 1.0;
  chain.c(count - 1) = 1.0;
  return chain;
}

}  // namespace foid
