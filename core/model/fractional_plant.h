#pragma once

#include <complex>
#include <vector>

namespace foid {

/// One term coefficient · s^order of a fractional transfer function.
struct FractionalTerm {
  double coefficient = 0.0;
  double order = 0.0;  ///< Real, ≥ 0; 0 is a constant term.
};

/// G(s) = Σ b_k s^{β_k} / Σ a_k s^{α_k}, orders any real ≥ 0 (paper eq. 7).
struct FractionalTransferFunction {
  std::vector<FractionalTerm> numerator;
  std::vector<FractionalTerm> denominator;
};

/// The fractional inertial plant G(s) = gain / (time_constant_s · s^fractional_order + 1)
/// of the paper's eq. (29). Validates its arguments (fields "plant.gain",
/// "plant.time_constant", "plant.alpha").
FractionalTransferFunction FractionalInertialPlant(double gain, double time_constant_s,
                                                    double fractional_order);

/// Checks the rules every plant must satisfy and returns it with terms of equal order
/// merged and zero coefficients dropped. `field` prefixes error paths ("plant").
/// Rules: finite coefficients and orders, orders ≥ 0 and ≤ 50, at least one non-zero term on
/// each side, proper (highest numerator order ≤ highest denominator order).
FractionalTransferFunction ValidatedPlant(const FractionalTransferFunction& plant,
                                          const char* field = "plant");

/// The exact fractional frequency response G(jω) (principal branch of s^order).
std::complex<double> FractionalFrequencyResponse(const FractionalTransferFunction& plant,
                                                 double frequency_rad_s);

}  // namespace foid
