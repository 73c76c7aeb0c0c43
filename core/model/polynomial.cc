#include "core/model/polynomial.h"

#include <algorithm>

namespace foid {

std::vector<double> PolynomialFromRoots(const std::vector<std::complex<double>>& roots) {
  std::vector<std::complex<double>> product{1.0};
  for (const std::complex<double>& root : roots) {
    product.push_back(0.0);
    for (std::size_t i = product.size() - 1; i > 0; --i) product[i] -= root * product[i - 1];
  }
  std::vector<double> real(product.size());
  std::transform(product.begin(), product.end(), real.begin(),
                 [](std::complex<double> value) { return value.real(); });
  return real;
}

std::vector<std::complex<double>> SortedEigenvalues(const Eigen::MatrixXd& matrix) {
  if (matrix.rows() == 0) return {};
  const Eigen::VectorXcd values = Eigen::EigenSolver<Eigen::MatrixXd>(matrix, false).eigenvalues();
  std::vector<std::complex<double>> sorted(values.data(), values.data() + values.size());
  std::sort(sorted.begin(), sorted.end(), [](auto left, auto right) {
    if (std::abs(left) != std::abs(right)) return std::abs(left) < std::abs(right);
    return left.real() < right.real();
  });
  return sorted;
}

}  // namespace foid
