#pragma once

// The check of a prior information matrix (InputDesignProblem::prior_information), apart from
// the design so that the spec parser can run it without the SDP.

#include <string>

#include <Eigen/Dense>

namespace foid {

/// Throws InvalidArgument on `field` unless `prior` is parameters × parameters, finite,
/// symmetric and positive semidefinite (to 1e-9 relative to its norm): an information matrix.
void RequirePriorInformation(const Eigen::MatrixXd& prior, int parameters,
                             const std::string& field);

}  // namespace foid
