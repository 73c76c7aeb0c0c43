#pragma once

#include <string>
#include <vector>

#include "core/model/state_space.h"

namespace foid {

/// Which rational filter approximates s^γ on a band.
enum class OraMethod {
  kOustaloup = 0,         ///< Oustaloup's recursive filter (paper eq. 9).
  kRefinedOustaloup = 1,  ///< Xue's refined filter, better at the band edges.
};

/// How to approximate fractional powers of s. Plain struct; defaults are the paper's.
struct OraOptions {
  double band_low_rad_s = 0.1;    ///< ω_b
  double band_high_rad_s = 100.0; ///< ω_h
  int pairs = 1;                  ///< N pole-zero pairs; the paper's "order n" has 2n+1 = N.
  OraMethod method = OraMethod::kOustaloup;
  /// Weights b and d of the refined filter (Xue's recommended 10 and 9).
  double refined_b = 10.0;
  double refined_d = 9.0;
};

/// Throws InvalidArgument (fields under `field`, e.g. "model_ora.band") unless
/// 0 < ω_b < ω_h, both finite, 1 ≤ pairs ≤ 50, and the refined weights are positive.
void ValidateOraOptions(const OraOptions& options, const std::string& field);

/// Zeros, poles (as positive corner frequencies: factors (s + ω)) and gain of Oustaloup's
/// filter for s^γ, 0 < γ < 1:
///   ω'_i = ω_b (ω_h/ω_b)^{(2i−1−γ)/(2N)},  ω_i = ω_b (ω_h/ω_b)^{(2i−1+γ)/(2N)},  K = ω_h^γ,
///   s^γ ≈ K Π_{i=1..N} (s + ω'_i)/(s + ω_i).
/// Source: Oustaloup et al., IEEE TCAS-I 47(1), 2000; the paper's eq. (9) with 2n+1 = N.
struct OustaloupFilter {
  std::vector<double> zero_corners_rad_s;
  std::vector<double> pole_corners_rad_s;
  double gain = 1.0;
};
OustaloupFilter OustaloupCorners(double fractional_power, int pairs, double band_low_rad_s,
                                 double band_high_rad_s);

/// A biproper state-space realization of the approximation of s^γ for 0 < γ < 1, as a
/// cascade of first-order sections (s + ω')/(s + ω) so that it stays well conditioned for
/// many pairs. The refined method appends Xue's second-order factor
///   (d s² + b ω_h s) / (d(1−γ) s² + b ω_h s + d γ)
/// (D. Xue, Fractional-Order Control Systems, De Gruyter 2017, §4.3), with the gain set so
/// that |filter(jω_c)| = ω_c^γ at the band centre ω_c = √(ω_b ω_h) (Xue's own gain
/// (d ω_h/b)^γ is off by the constant factor (d/b)^γ across the band).
StateSpace FractionalPowerApproximation(double fractional_power, const OraOptions& options);

/// s^{-count}: an exact chain of `count` integrators (count ≥ 0; count = 0 is unity).
StateSpace IntegratorChain(int count);

}  // namespace foid
