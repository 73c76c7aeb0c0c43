#include "core/model/discrete_oe_model.h"
#include "core/invariant.h"

#include <cstdlib>

namespace foid {

std::vector<double> DiscreteOeModel::Theta() const {
  std::vector<double> theta(b);
  theta.insert(theta.end(), f.begin() + 1, f.end());
  return theta;
}

DiscreteOeModel DiscreteOeModel::WithTheta(const std::vector<double>& theta) const {
  FOID_INVARIANT(static_cast<int>(theta.size()) == parameters());
  DiscreteOeModel out = *this;
  std::copy(theta.begin(), theta.begin() + numerator_terms(), out.b.begin());
  std::copy(theta.begin() + numerator_terms(), theta.end(), out.f.begin() + 1);
  return out;
}

std::complex<double> DiscreteOeModel::FrequencyResponse(double frequency_rad_s) const {
  const std::complex<double> z_inverse =
      std::exp(std::complex<double>(0.0, -frequency_rad_s * sampling_period_s));
  std::complex<double> numerator = 0.0;
  std::complex<double> power = std::pow(z_inverse, delay);
  for (double coefficient : b) {
    numerator += coefficient * power;
    power *= z_inverse;
  }
  std::complex<double> denominator = 0.0;
  power = 1.0;
  for (double coefficient : f) {
    denominator += coefficient * power;
    power *= z_inverse;
  }
  return numerator / denominator;
}

double DiscreteOeModel::DcGain() const {
  double numerator = 0.0;
  double denominator = 0.0;
  for (double coefficient : b) numerator += coefficient;
  for (double coefficient : f) denominator += coefficient;
  return numerator / denominator;
}

std::vector<double> DiscreteOeModel::Filter(const std::vector<double>& input) const {
  const long n = static_cast<long>(input.size());
  std::vector<double> output(n, 0.0);
  for (long t = 0; t < n; ++t) {
    double value = 0.0;
    for (long i = 0; i < static_cast<long>(b.size()); ++i) {
      const long k = t - delay - i;
      if (k >= 0) value += b[i] * input[k];
    }
    for (long i = 1; i < static_cast<long>(f.size()); ++i) {
      if (t - i >= 0) value -= f[i] * output[t - i];
    }
    output[t] = value;
  }
  return output;
}

}  // namespace foid
