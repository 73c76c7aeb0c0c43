#pragma once

#include <complex>
#include <vector>

namespace foid {

/// Output-error model y(t) = q^{−nk} B(q)/F(q) u(t) + e(t)  (paper eq. 30).
///   B(q) = b_0 + b_1 q⁻¹ + … + b_{nb−1} q^{−(nb−1)}
///   F(q) = 1 + f_1 q⁻¹ + … + f_nf q^{−nf}      (f[0] is the monic 1)
/// The parameter vector θ = [b_0 … b_{nb−1}, f_1 … f_nf] (the paper's θ for α = 1 is
/// [b_0, f_1] with nk = 1).
struct DiscreteOeModel {
  std::vector<double> b;
  std::vector<double> f{1.0};
  int delay = 0;  ///< nk, whole samples.
  double sampling_period_s = 0.0;

  int numerator_terms() const { return static_cast<int>(b.size()); }
  int denominator_order() const { return static_cast<int>(f.size()) - 1; }
  int parameters() const { return numerator_terms() + denominator_order(); }

  /// θ = [b…, f_1…]; and the inverse (sizes must match this model's structure).
  std::vector<double> Theta() const;
  DiscreteOeModel WithTheta(const std::vector<double>& theta) const;

  /// G(e^{jωTs}), ω in rad/s.
  std::complex<double> FrequencyResponse(double frequency_rad_s) const;
  /// B(1)/F(1).
  double DcGain() const;
  /// y = q^{−nk} B/F u from zero initial conditions.
  std::vector<double> Filter(const std::vector<double>& input) const;
};

}  // namespace foid
