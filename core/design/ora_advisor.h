#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/model/fractional_plant.h"
#include "core/model/ora.h"

namespace foid {

/// Which θ entries of a candidate model count as estimated (the spec's "model.free" by name;
/// a list of indices does not carry over to other structures and counts as "all").
enum class AdvisedFree { kAll = 0, kNumerator = 1, kDenominator = 2 };

/// What the ORA advisor needs: the plant, the spec's model ORA, the experiment and its input.
struct OraAdviceProblem {
  FractionalTransferFunction plant;
  OraOptions model_ora;
  /// The high-fidelity reference G_ref; nullopt: DefaultReferenceOra.
  std::optional<OraOptions> reference;
  double sampling_period_s = 0.05;
  std::int64_t samples = 500;   ///< N
  double noise_variance = 0.1;  ///< λ, (output units)²
  std::vector<double> spectrum{1.0};  ///< c of Φu(ω) = c_0 + 2 Σ c_k cos kω, (input units)²
  int max_pairs = 20;           ///< P: candidates have 1 … P pairs.
  AdvisedFree free = AdvisedFree::kAll;
};

/// One candidate ORA and the two powers the advisor compares, in (output units)².
struct OraCandidate {
  OraOptions ora;
  int states = 0;      ///< Of the continuous (and discrete) model.
  int parameters = 0;  ///< n: the estimated θ entries of its OE model.
  /// b² = (1/2π) ∫ |G_ref(e^{jω}) − G_p(e^{jω})|² Φu(ω) dω.
  double bias_power = 0.0;
  double quadrature_error = 0.0;  ///< Bound on the quadrature error of bias_power.
  double error_power = 0.0;       ///< λ n / N.
  double ratio = 0.0;             ///< bias_power / error_power; ≤ 1 meets the criterion.
};

struct OraAdvice {
  OraOptions reference;
  bool reference_from_spec = false;  ///< The spec's plant_ora was finer than the default.
  /// b² between the reference and the next coarser default (40 pairs, band 4 decades wider
  /// than the data's): how much the reference itself may still move the bias powers.
  double reference_change = 0.0;
  double data_band_low_rad_s = 0.0;   ///< 2π / (N Ts)
  double data_band_high_rad_s = 0.0;  ///< π / Ts (Nyquist)
  std::vector<OraCandidate> candidates;  ///< By band, then pairs.
  std::optional<std::size_t> chosen;     ///< Index into candidates.
  OraCandidate model_ora;                ///< The spec's own model ORA.
  std::vector<std::string> warnings;
  int grid_points = 0;
};

/// The bands the advisor tries: the spec's model_ora band, then the data band
/// [2π/(N Ts), π/Ts] widened by 1, 2 and 3 decades (geometrically centred).
std::vector<OraOptions> CandidateBands(const OraOptions& model_ora, double sampling_period_s,
                                       std::int64_t samples);

inline constexpr int kDefaultReferencePairs = 50;
/// The default reference: kDefaultReferencePairs = 50 pairs (Oustaloup) over the data band widened by 5 decades, two
/// more than the widest candidate band and 2.5 times the densest candidate's pairs.
OraOptions DefaultReferenceOra(double sampling_period_s, std::int64_t samples);

/// True when `ora` may serve as the reference: more pairs than every candidate and a band
/// that contains every candidate band.
bool IsFinerReference(const OraOptions& ora, const OraOptions& model_ora, double sampling_period_s,
                      std::int64_t samples, int max_pairs);

/// The ORA advisor (docs/design.md, "ORA advisor"). The criterion: the ORA's bias is the output
/// error power b² it causes under the designed input (OraCandidate::bias_power, discrete-time
/// ZOH models, G_ref the reference), and it must not exceed the identification error the design
/// achieves, the expected output error power of the estimated model, λ n / N. For an OE model
/// of the true structure this is asymptotically exact: Cov θ̂ = λ R⁻¹/N with R = (1/2π)∫ F_θ F_θ*
/// Φu (Ljung, System Identification, 2nd ed. 1999, §9.3), and to first order
/// E (1/2π)∫|Ĝ − G|² Φu = E Δθᵀ R Δθ = tr(R λ R⁻¹/N) = λ n/N.
/// Candidates: 1 … max_pairs pairs on each of CandidateBands; the choice is the fewest states
/// with ratio ≤ 1, ties to the narrowest band. A warning when the spec's model_ora has ratio > 1,
/// and when no candidate meets the criterion. The integrals: MakeFrequencyGrid /
/// IntegrateOutputError (core/design/output_error_power.h).
/// Throws InvalidArgument on "noise_variance" (> 0), "samples" (≥ 1), "advise.max_pairs"
/// (1 … 50), "design.spectrum" (non-empty, finite, c_0 > 0).
OraAdvice AdviseOra(const OraAdviceProblem& problem);

}  // namespace foid
