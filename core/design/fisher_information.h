#pragma once

#include <vector>

#include <Eigen/Dense>

#include "core/model/discrete_oe_model.h"

namespace foid {

/// A single-input, multi-output discrete state space
///   x(t+1) = A x(t) + B u(t),   y(t) = C x(t) + D u(t),   y ∈ R^p,
/// whose impulse response is γ_0 = D, γ_t = C A^{t−1} B (t ≥ 1).
struct VectorFilterRealization {
  Eigen::MatrixXd a;  ///< n × n, stable.
  Eigen::VectorXd b;  ///< n.
  Eigen::MatrixXd c;  ///< p × n.
  Eigen::VectorXd d;  ///< p.
};

/// The gradient filter F_θ(q) = ∂G(q,θ)/∂θ_i of the OE model G = q^{−nk} B(q)/F(q), one
/// output per index in `free` (indices into θ = [b_0 … b_{nb−1}, f_1 … f_nf]):
///   ∂G/∂b_i = q^{−nk−i} / F(q),      ∂G/∂f_i = −q^{−i} q^{−nk} B(q) / F(q)².
/// Realized as the cascade w = u/F, v = q^{−nk} B/F w, with outputs w(t−nk−i) for b_i and
/// −v(t−i) for f_i: F² is never expanded, and the states are lagged copies of w and v.
/// Validates the model and `free` as ComputeFisherInformationBasis does.
VectorFilterRealization OeGradientFilter(const DiscreteOeModel& model,
                                         const std::vector<int>& free);

/// The affine FIM basis of an input design with an FIR spectrum.
///
/// For Φu(ω) = c_0 + 2 Σ_{k=1}^{m−1} c_k cos(kω) the per-sample Fisher information is
///   M(c) = (1/λ0) (1/2π) ∫_{−π}^{π} Φu(ω) Re{F_θ(e^{jω}) F_θ(e^{jω})*} dω = Σ_k c_k M_k,
/// with γ_t the impulse response of F_θ,
///   M_0 = (1/λ0) Σ_t γ_t γ_tᵀ,   M_k = (1/λ0) Σ_t (γ_t γ_{t+k}ᵀ + γ_{t+k} γ_tᵀ)  (k ≥ 1).
/// Source: Jakowluk & Świercz 2025, §3 (after Jansson & Hjalmarsson 2005).
struct FisherInformationBasis {
  std::vector<Eigen::MatrixXd> terms;  ///< M_0 … M_{m−1}, each symmetric, n_free × n_free.
  double noise_variance = 0.0;         ///< λ0.
  std::vector<int> free;               ///< θ indices, in the order of the matrix rows.
};

/// Computes M_0 … M_{m−1} (m = fir_length) exactly, without truncated sums: with the
/// realization of OeGradientFilter and P the solution of the discrete Lyapunov equation
/// P = A P Aᵀ + B Bᵀ, the autocovariances R_k = Σ_t γ_{t+k} γ_tᵀ are
///   R_0 = C P Cᵀ + D Dᵀ,   R_k = C A^{k−1} (A P Cᵀ + B Dᵀ)  (k ≥ 1),
/// and M_0 = R_0/λ0, M_k = (R_k + R_kᵀ)/λ0.
/// Throws InvalidArgument on "noise_variance" (must be > 0 and finite),
/// "design.fir_length" (2 … 1000), "model.free" (non-empty, distinct, in 0 … nb+nf−1),
/// "model.b" / "model.f" / "model.delay" (non-empty finite B, monic stable F, nk ≥ 0).
FisherInformationBasis ComputeFisherInformationBasis(const DiscreteOeModel& model,
                                                     const std::vector<int>& free,
                                                     double noise_variance, int fir_length);

/// M(c) = Σ_k c_k M_k. Throws InvalidArgument on "design.spectrum" unless c has one finite
/// entry per basis term.
Eigen::MatrixXd FisherInformation(const FisherInformationBasis& basis,
                                  const std::vector<double>& c);

/// Weighting of the frequency-error application cost
///   Vapp(θ) = (1/2π) ∫_{−π}^{π} |G(e^{jω},θ) − G(e^{jω},θ0)|² W(ω) dω.
enum class ApplicationCriterion {
  kFrequencyError = 0,          ///< W = 1.
  kRelativeFrequencyError = 1,  ///< W = 1/|G0(e^{jω})|².
};

/// The Hessian of Vapp at θ0 over the free parameters,
///   V''app = 2 (1/2π) ∫_{−π}^{π} Re{F_θ(e^{jω}) F_θ(e^{jω})*} W(ω) dω,
/// computed exactly with the Lyapunov route of ComputeFisherInformationBasis applied to a
/// filter H F_θ with |H|² = W. For W = 1, H = 1 and V''app = 2 R_0. For W = 1/|G0|²,
/// H = q^{nk} F/B̃ where B̃ is the minimum-phase spectral equivalent of B (zeros outside
/// the unit circle reflected to 1/z̄ and the gain rescaled, so |B̃| = |B| on the circle):
///   H ∂G/∂b_i = q^{−i}/B̃,   H ∂G/∂f_i = −q^{−i} (B/B̃)/F.
/// With a minimum-phase B these are the familiar (∂G/∂θ)/G0 = q^{−i}/B and −q^{−i}/F. With a
/// non-minimum-phase B the all-pass B/B̃ must stay on the f-entries: replacing B by B̃ in
/// (∂G/∂θ)/G0 alone would keep |.|² of each entry but change the b–f cross terms.
/// Throws InvalidArgument on "design.application.criterion" for the relative criterion if
/// B is identically zero or has a zero on the unit circle (within 1e-9), where W is not
/// integrable; validates the model and `free` as ComputeFisherInformationBasis does.
Eigen::MatrixXd ApplicationHessian(const DiscreteOeModel& model, const std::vector<int>& free,
                                   ApplicationCriterion criterion);

}  // namespace foid
