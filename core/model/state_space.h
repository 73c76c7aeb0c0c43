#pragma once

#include <complex>

#include <Eigen/Dense>

namespace foid {

/// A single-input single-output linear time-invariant system in state-space form.
///
///   continuous (sampling_period_s == 0):  x' = A x + B u,        y = C x + D u
///   discrete   (sampling_period_s  > 0):  x(k+1) = A x(k) + B u(k), y(k) = C x(k) + D u(k)
///
/// One timebase field, as in python-control: 0 means continuous time.
struct StateSpace {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  Eigen::RowVectorXd c;
  double d = 0.0;
  double sampling_period_s = 0.0;

  int states() const { return static_cast<int>(a.rows()); }
  bool is_discrete() const { return sampling_period_s > 0.0; }

  /// G(jω) for a continuous system, G(e^{jωTs}) for a discrete one; ω in rad/s.
  std::complex<double> FrequencyResponse(double frequency_rad_s) const;

  /// G evaluated at an arbitrary complex point (s or z).
  std::complex<double> Evaluate(std::complex<double> point) const;

  /// Steady-state gain: G(0) (continuous) or G(1) (discrete).
  double DcGain() const;
};

/// The static gain y = gain · u (no states).
StateSpace StaticGain(double gain);

/// y = second(first(u)): the output of `first` drives `second`.
StateSpace Series(const StateSpace& first, const StateSpace& second);

/// y = gain · system(u).
StateSpace Scaled(const StateSpace& system, double gain);

/// The inverse of a biproper system (D ≠ 0): u = system⁻¹(y).
StateSpace Inverse(const StateSpace& system);

}  // namespace foid
