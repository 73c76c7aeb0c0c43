#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace foid {

/// Coefficients of Π (x − r_i), highest power first (leading 1). Complex roots must come in
/// conjugate pairs; the imaginary residue of the product is dropped.
std::vector<double> PolynomialFromRoots(const std::vector<std::complex<double>>& roots);

/// Eigenvalues of a real square matrix, sorted by increasing magnitude (ties by real part).
std::vector<std::complex<double>> SortedEigenvalues(const Eigen::MatrixXd& matrix);

}  // namespace foid
