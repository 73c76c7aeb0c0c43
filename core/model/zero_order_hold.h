#pragma once

#include "core/model/discrete_oe_model.h"
#include "core/model/state_space.h"

namespace foid {

/// Exact zero-order-hold discretization: exp([[A, B], [0, 0]]·Ts) = [[Ad, Bd], [0, 1]],
/// Cd = C, Dd = D. Refuses a discrete input (a programming error) and Ts ≤ 0
/// (InvalidArgument on "sampling_time").
StateSpace DiscretizeZeroOrderHold(const StateSpace& continuous, double sampling_period_s);

/// The OE model B(q)/F(q) of a discrete state-space system: F is the characteristic
/// polynomial of Ad, and the full numerator is the first n+1 terms of F(q)·H(q), with
/// H's Markov parameters h_0 = D, h_i = C Ad^{i−1} Bd. Leading numerator coefficients that
/// vanish (relative to the largest, 1e-12) become the delay nk.
DiscreteOeModel OeModelFromStateSpace(const StateSpace& discrete);

}  // namespace foid
