#pragma once

#include <complex>
#include <vector>

#include "core/model/fractional_plant.h"
#include "core/model/ora.h"
#include "core/model/state_space.h"

namespace foid {

/// The integer-order (rational) approximation of a fractional plant.
struct ContinuousModel {
  StateSpace state_space;  ///< Continuous, built from factored sections (well conditioned).
  std::vector<std::complex<double>> poles;  ///< rad/s, by increasing magnitude.
  std::vector<std::complex<double>> zeros;  ///< Finite transmission zeros, rad/s.
  /// Expanded coefficients, highest power of s first. For display and comparison only:
  /// with many pairs they are ill conditioned, so nothing downstream computes with them.
  std::vector<double> numerator;
  std::vector<double> denominator;
};

/// Replaces every s^α of the plant by s^⌊α⌋ times the ORA of s^{α−⌊α⌋} (integer orders
/// exactly), and realizes the resulting rational transfer function.
///
/// Realization: with the leading denominator term a_L s^{α_L}, G = N(s)/(1 + D(s)) where
/// N and D are sums of proper operators c · s^{−m} · R_γ(s)/R_{γ_L}(s). Terms with the
/// same fractional part γ share one operator R_γ/R_{γ_L} followed by one tapped chain of
/// integrators, and numerator terms reuse the denominator's taps, so the realization is
/// minimal for the usual plants (k/(T s^α + 1), integer-order polynomials, commensurate
/// orders with at most one tap depth per fractional part) without ever expanding a
/// polynomial; otherwise a redundant mode per extra depth (a structural pole-zero
/// cancellation: exact in theory, so the response is right but the OE model is larger).
/// The loop 1 + D is closed in state space.
ContinuousModel ApproximateFractionalPlant(const FractionalTransferFunction& plant,
                                           const OraOptions& options);

/// Finite invariant zeros of a SISO state-space system (generalized eigenvalues of the
/// Rosenbrock pencil), by increasing magnitude.
std::vector<std::complex<double>> TransmissionZeros(const StateSpace& system);

}  // namespace foid
