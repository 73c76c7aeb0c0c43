#include "core/model/zero_order_hold.h"

#include <cmath>
#include <cstdlib>

#include <unsupported/Eigen/MatrixFunctions>

#include "core/invalid_argument.h"
#include "core/model/polynomial.h"
#include "core/invariant.h"

namespace foid {

StateSpace DiscretizeZeroOrderHold(const StateSpace& continuous, double sampling_period_s) {
  FOID_INVARIANT(!continuous.is_discrete());  // only continuous systems are discretized
  RequireFinite(sampling_period_s, "sampling_time");
  Require(sampling_period_s > 0.0, "sampling_time",
          "must be > 0 seconds (got " + FormatValue(sampling_period_s) + ")");
  const int n = continuous.states();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + 1, n + 1);
  augmented.topLeftCorner(n, n) = continuous.a * sampling_period_s;
  augmented.topRightCorner(n, 1) = continuous.b * sampling_period_s;
  const Eigen::MatrixXd exponential = augmented.exp();
  StateSpace discrete;
  discrete.a = exponential.topLeftCorner(n, n);
  discrete.b = exponential.topRightCorner(n, 1);
  discrete.c = continuous.c;
  discrete.d = continuous.d;
  discrete.sampling_period_s = sampling_period_s;
  return discrete;
}

DiscreteOeModel OeModelFromStateSpace(const StateSpace& discrete) {
  FOID_INVARIANT(discrete.is_discrete());
  const int n = discrete.states();
  const std::vector<double> f = PolynomialFromRoots(SortedEigenvalues(discrete.a));
  std::vector<double> markov(n + 1);
  markov[0] = discrete.d;
  Eigen::VectorXd power_b = discrete.b;
  for (int i = 1; i <= n; ++i) {
    markov[i] = (discrete.c * power_b)(0);
    power_b = discrete.a * power_b;
  }
  std::vector<double> numerator(n + 1, 0.0);
  double largest = 0.0;
  for (int k = 0; k <= n; ++k) {
    for (int i = 0; i <= k; ++i) numerator[k] += f[i] * markov[k - i];
    largest = std::max(largest, std::abs(numerator[k]));
  }
  DiscreteOeModel model;
  model.f = f;
  model.sampling_period_s = discrete.sampling_period_s;
  int delay = 0;
  while (delay < n && std::abs(numerator[delay]) <= 1e-12 * largest) ++delay;
  model.delay = delay;
  model.b.assign(numerator.begin() + delay, numerator.end());
  return model;
}

}  // namespace foid
