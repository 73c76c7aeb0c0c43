#include "core/simulation/fractional_step_response.h"

#include <cmath>

#include "core/invalid_argument.h"

namespace foid {
namespace {

std::vector<double> GrunwaldWeights(double order, int count) {
  std::vector<double> weights(count + 1);
  weights[0] = 1.0;
  for (int j = 1; j <= count; ++j) weights[j] = weights[j - 1] * (1.0 - (order + 1.0) / j);
  return weights;
}

// Σ_i c_i h^{−α_i} w_j^{(α_i)} for j = 0 … steps: one combined kernel per side, so each
// step costs one convolution however many terms the plant has.
std::vector<double> CombinedKernel(const std::vector<FractionalTerm>& terms, double h, int steps) {
  std::vector<double> kernel(steps + 1, 0.0);
  for (const FractionalTerm& term : terms) {
    const std::vector<double> weights = GrunwaldWeights(term.order, steps);
    const double scale = term.coefficient * std::pow(h, -term.order);
    for (int j = 0; j <= steps; ++j) kernel[j] += scale * weights[j];
  }
  return kernel;
}

}  // namespace

std::vector<double> FractionalStepResponse(const FractionalTransferFunction& plant,
                                           double step_size_s, int steps) {
  Require(std::isfinite(step_size_s) && step_size_s > 0.0, "step_size", "must be finite and > 0");
  Require(steps >= 1 && steps <= 100000, "steps", "must be from 1 to 100000");
  const FractionalTransferFunction valid = ValidatedPlant(plant);
  const std::vector<double> left = CombinedKernel(valid.denominator, step_size_s, steps);
  const std::vector<double> right = CombinedKernel(valid.numerator, step_size_s, steps);
  // Rest at t = 0 (y_0 = u_0 = 0) and u = 1 for t > 0, so the right side at step k is
  // Σ_{j<k} right_j: the step is taken as starting at 0⁺, as the Laplace 1/s does.
  std::vector<double> y(steps + 1, 0.0);
  double input_side = 0.0;
  for (int k = 1; k <= steps; ++k) {
    input_side += right[k - 1];
    double history = 0.0;
    for (int j = 1; j <= k; ++j) history += left[j] * y[k - j];
    y[k] = (input_side - history) / left[0];
  }
  return y;
}

}  // namespace foid
