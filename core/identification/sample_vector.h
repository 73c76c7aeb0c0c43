#pragma once

#include <vector>

#include <Eigen/Core>

namespace foid {

// A copy of a record's samples as an Eigen vector: the identification code does its algebra in
// Eigen, while records arrive as std::vector from the job layer.
inline Eigen::VectorXd ToEigen(const std::vector<double>& samples) {
  return Eigen::Map<const Eigen::VectorXd>(samples.data(), static_cast<Eigen::Index>(samples.size()));
}

}  // namespace foid
