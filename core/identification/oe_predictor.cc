#include "core/identification/oe_predictor.h"
#include "core/invariant.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace foid {

Eigen::VectorXd FilterByInverseDenominator(const std::vector<double>& f,
                                           const Eigen::VectorXd& signal) {
  const Eigen::Index n = signal.size();
  const Eigen::Index order = static_cast<Eigen::Index>(f.size()) - 1;
  Eigen::VectorXd filtered(n);
  for (Eigen::Index t = 0; t < n; ++t) {
    double value = signal[t];
    for (Eigen::Index i = 1; i <= order && i <= t; ++i) value -= f[i] * filtered[t - i];
    filtered[t] = value;
  }
  return filtered;
}

OutputErrorPrediction PredictOutputError(const DiscreteOeModel& model,
                                         const Eigen::VectorXd& input) {
  OutputErrorPrediction prediction;
  prediction.filtered_input = FilterByInverseDenominator(model.f, input);
  const Eigen::Index n = input.size();
  prediction.output = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < model.numerator_terms(); ++i) {
    const Eigen::Index shift = model.delay + i;
    if (shift >= n) break;
    prediction.output.tail(n - shift) += model.b[i] * prediction.filtered_input.head(n - shift);
  }
  return prediction;
}

Eigen::MatrixXd OutputErrorSensitivities(const DiscreteOeModel& model,
                                         const OutputErrorPrediction& prediction,
                                         const std::vector<int>& free) {
  const Eigen::Index n = prediction.output.size();
  const int nb = model.numerator_terms();
  bool any_denominator = false;
  for (int index : free) any_denominator = any_denominator || index >= nb;
  // ŷ / F is shared by every f column; skip the filtering when none is free.
  const Eigen::VectorXd filtered_output = any_denominator
                                              ? FilterByInverseDenominator(model.f, prediction.output)
                                              : Eigen::VectorXd();
  Eigen::MatrixXd sensitivities = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(free.size()));
  for (std::size_t column = 0; column < free.size(); ++column) {
    const int index = free[column];
    FOID_INVARIANT(index >= 0 && index < model.parameters());
    const Eigen::Index col = static_cast<Eigen::Index>(column);
    if (index < nb) {
      const Eigen::Index shift = model.delay + index;
      if (shift < n) {
        sensitivities.col(col).tail(n - shift) = prediction.filtered_input.head(n - shift);
      }
    } else {
      const Eigen::Index shift = index - nb + 1;
      if (shift < n) sensitivities.col(col).tail(n - shift) = -filtered_output.head(n - shift);
    }
  }
  return sensitivities;
}

bool IsStableDenominator(const std::vector<double>& f) {
  if (f.empty()) return false;
  for (double coefficient : f) {
    if (!std::isfinite(coefficient)) return false;
  }
  // a[0..n] in powers of z^{-1}, monic: a[0] = 1.
  std::vector<double> a(f.begin(), f.end());
  for (std::size_t n = a.size() - 1; n >= 1; --n) {
    const double reflection = a[n];
    if (!(std::abs(reflection) < 1.0)) return false;
    const double scale = 1.0 - reflection * reflection;
    std::vector<double> reduced(n);
    reduced[0] = 1.0;
    for (std::size_t i = 1; i < n; ++i) reduced[i] = (a[i] - reflection * a[n - i]) / scale;
    a = std::move(reduced);
  }
  return true;
}

void ZeroWarmUp(Eigen::VectorXd& residual, long warm_up) {
  residual.head(std::min<Eigen::Index>(warm_up, residual.size())).setZero();
}

void ZeroWarmUpRows(Eigen::MatrixXd& sensitivities, long warm_up) {
  sensitivities.topRows(std::min<Eigen::Index>(warm_up, sensitivities.rows())).setZero();
}

}  // namespace foid
