#pragma once

#include <vector>

#include "core/identification/oe_identification.h"
#include "core/model/discrete_oe_model.h"

namespace foid {

/// The orders of an OE model y = q^{−nk} B(q)/F(q) u + e: nb numerator coefficients
/// (b_0 … b_{nb−1}), nf denominator coefficients (f_1 … f_nf) and the delay nk in samples.
struct OeStructure {
  int nb = 1;
  int nf = 1;
  int nk = 1;  ///< MATLAB's oe default.
};

/// Throws InvalidArgument on "model.structure.nb" (1..100), "model.structure.nf" (0..100),
/// "model.structure.nk" (0..10^4) and "model.structure" when `samples` leave fewer
/// regression rows than 2 (nb + nf): the rows are t = max(nf, nk + nb − 1) … N − 1.
void ValidateOeStructure(const OeStructure& structure, std::size_t samples);

/// Where an OE search starts when no model is known: the steps and their losses.
struct OeInitialization {
  DiscreteOeModel arx;           ///< Least-squares ARX fit (F possibly reflected stable).
  DiscreteOeModel instrumental;  ///< After the instrumental-variable refinement.
  double arx_loss = 0.0;         ///< OE loss V = (1/2N) Σ (y − B/F u)² of each model.
  double instrumental_loss = 0.0;
  int instrumental_iterations = 0;  ///< SRIV passes run (0 when nf = 0).
  bool stabilized = false;          ///< Some step's F had roots reflected into the unit disc.
};

/// An OE model from the data alone, for nf ≥ 1 in three steps:
///  1. ARX least squares: F(q) y = q^{−nk} B(q) u + e, a linear regression on past y and u
///     (biased for OE data, since the equation error F e is coloured, but a stable start).
///  2. The simplified refined instrumental-variable method (SRIV; P. C. Young, "The
///     refined instrumental variable method", J. Européen des Systèmes Automatisés 42
///     (2008) 149-179; Ljung, System Identification, 2nd ed., §15.2): with the current
///     (B, F), prefilter u and y by 1/F, take as instruments the prefiltered noise-free
///     output x = q^{−nk} B/F u in place of y, and solve Σ ζ φᵀ θ = Σ ζ y_f. For OE data the
///     1/F prefilter whitens the equation error, so the estimate is consistent and its
///     covariance close to the PEM's. At most 10 passes, until ‖Δθ‖ ≤ 10⁻⁸ ‖θ‖.
///  3. (the caller's) the prediction-error search from there.
/// An F with roots on or outside the unit circle has them reflected (z → 1/z̄, |z| = 1 → 0.99)
/// so that every step yields a stable predictor. nf = 0 is an FIR model, linear in b:
/// both models are the least-squares fit, which is already the OE minimum.
/// The signals must be valid (see IdentifyOutputError) and the structure too.
OeInitialization InitializeOutputError(const std::vector<double>& input,
                                       const std::vector<double>& output,
                                       const OeStructure& structure, double sampling_period_s);

/// The estimate of a structure-only identification and its starting point.
struct OeStructureEstimate {
  OeInitialization initialization;
  OeEstimate estimate;  ///< IdentifyOutputError from initialization.instrumental, θ all free.
};

/// ARX → SRIV → PEM (all of θ free). Validates the data ("data.u", "data.y"), the
/// structure (ValidateOeStructure) and the options as IdentifyOutputError does.
OeStructureEstimate IdentifyOutputErrorFromData(const std::vector<double>& input,
                                                const std::vector<double>& output,
                                                const OeStructure& structure,
                                                double sampling_period_s,
                                                const IdentificationOptions& options = {});

}  // namespace foid
