#include "core/design/prior_information.h"

#include "core/invalid_argument.h"

namespace foid {

void RequirePriorInformation(const Eigen::MatrixXd& prior, int parameters,
                             const std::string& field) {
  const auto n = static_cast<Eigen::Index>(parameters);
  Require(prior.rows() == n && prior.cols() == n, field,
          "must be " + std::to_string(n) + "×" + std::to_string(n) +
              " (one row and column per free parameter, in the order of model.free; got " +
              std::to_string(prior.rows()) + "×" + std::to_string(prior.cols()) + ")");
  Require(prior.allFinite(), field, "must be finite");
  Require((prior - prior.transpose()).norm() <= 1e-9 * (1.0 + prior.norm()), field,
          "must be symmetric");
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(prior, Eigen::EigenvaluesOnly)
                              .eigenvalues()(0);
  Require(smallest >= -1e-9 * (1.0 + prior.norm()), field,
          "must be positive semidefinite (an information matrix; its smallest eigenvalue is " +
              FormatValue(smallest) + ")");
}

}  // namespace foid
