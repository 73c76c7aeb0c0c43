#pragma once

#include <complex>
#include <vector>

#include "core/model/state_space.h"

namespace foid {

/// Quadrature points on (0, π] rad/sample for integrals of (1/π)∫_0^π f(ω) dω whose
/// integrand has features at every scale from `lowest_rad_per_sample` up (the corners of a
/// discretized ORA model span many decades, so a uniform grid would need ~10^6 points).
/// Panels: [0, ω_0] with ω_0 = lowest/1000, then geometric panels of 1/10 decade up to π,
/// none wider than min(0.05, π/(2m)) so that the cosines of an m-tap FIR spectrum are
/// resolved too. On each panel the 15-point Gauss-Kronrod rule (Boost.Math's nodes), whose
/// embedded 7-point Gauss rule gives a per-panel error estimate.
struct FrequencyGrid {
  std::vector<double> omega;     ///< rad/sample, increasing.
  std::vector<double> kronrod;   ///< Weights of the 15-point rule (sum: π).
  std::vector<double> gauss;     ///< Weights of the embedded 7-point rule (0 off its nodes).
  std::vector<int> panel;        ///< The panel of each point.
  int panels = 0;
};
/// Throws InvalidArgument on "advise.frequency" unless 0 < lowest < π and 1 ≤ m ≤ 1000.
FrequencyGrid MakeFrequencyGrid(double lowest_rad_per_sample, int fir_length);

/// G(e^{jω}) = C (e^{jω} I − A)⁻¹ B + D of a discrete SISO system at each ω (rad/sample).
/// A is reduced to Hessenberg form once (A = Q H Qᵀ), so each point costs one O(n²)
/// elimination: the polynomials B/F of a many-pair ORA model are too ill conditioned for this.
std::vector<std::complex<double>> DiscreteFrequencyResponse(const StateSpace& discrete,
                                                            const std::vector<double>& omega);

/// Φu(ω) = c_0 + 2 Σ_{k≥1} c_k cos kω.
double FirSpectrum(const std::vector<double>& c, double omega);

/// b² = (1/2π) ∫_{−π}^{π} |G_a(e^{jω}) − G_b(e^{jω})|² Φu(ω) dω, the output error power that
/// replacing G_a by G_b causes under an input of spectrum Φu (c as in FirSpectrum), in
/// (output units)² when Φu is in (input units)²; the responses are on `grid`.
struct OutputErrorPower {
  double power = 0.0;
  /// Σ over panels of |K15 − G7|: a conservative bound of the quadrature error (the K15
  /// result is typically orders of magnitude more accurate than the G7 it is compared with).
  double error_estimate = 0.0;
};
OutputErrorPower IntegrateOutputError(const FrequencyGrid& grid,
                                      const std::vector<std::complex<double>>& response_a,
                                      const std::vector<std::complex<double>>& response_b,
                                      const std::vector<double>& c);
/// The same with Φu already on the grid (SpectrumOnGrid): one spectrum, many models.
OutputErrorPower IntegrateOutputErrorOnGrid(const FrequencyGrid& grid,
                                            const std::vector<std::complex<double>>& response_a,
                                            const std::vector<std::complex<double>>& response_b,
                                            const std::vector<double>& spectrum_on_grid);
/// Φu at every point of the grid.
std::vector<double> SpectrumOnGrid(const FrequencyGrid& grid, const std::vector<double>& c);

}  // namespace foid
