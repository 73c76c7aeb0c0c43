#pragma once

#include <vector>

#include "core/model/fractional_plant.h"

namespace foid {

/// The unit-step response y(t) of the exact fractional plant
///   Σ_i a_i D^{α_i} y = Σ_i b_i D^{β_i} u,  u(t) = 1 for t ≥ 0, zero initial state,
/// at t = k·h, k = 0 … steps (y_0 = 0: rest, the step starts at 0⁺), by the implicit Grünwald–Letnikov scheme:
///   D^α x(kh) ≈ h^{−α} Σ_{j=0}^{k} w_j^{(α)} x((k−j)h),  w_0 = 1, w_j = w_{j−1}(1 − (α+1)/j).
/// Solving for y(kh) at every step gives a first-order accurate (O(h)) response that needs
/// no rational approximation, hence a reference for the ORA model's step response
/// (I. Podlubny, "Fractional Differential Equations", Academic Press 1999, §7.2-7.3).
/// Cost O(steps² · terms); steps ≤ 10^5.
///
/// Throws InvalidArgument on "step_size" (finite, > 0), "steps" (1 … 10^5) and, through
/// ValidatedPlant, on the plant's rules ("plant").
std::vector<double> FractionalStepResponse(const FractionalTransferFunction& plant,
                                           double step_size_s, int steps);

}  // namespace foid
