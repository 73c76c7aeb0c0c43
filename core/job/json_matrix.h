#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "core/model/state_space.h"

namespace foid {

/// A matrix as a JSON list of rows.
inline nlohmann::json MatrixJson(const Eigen::MatrixXd& matrix) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) row.push_back(matrix(i, j));
    rows.push_back(row);
  }
  return rows;
}

/// A state-space system as {"a", "b", "c", "d"}: A n×n, B n×1, C 1×n as lists of rows, D a
/// number (the shapes MATLAB's ss() and python-control's ss() take).
inline nlohmann::json StateSpaceJson(const StateSpace& system) {
  return {{"a", MatrixJson(system.a)},
          {"b", MatrixJson(system.b)},
          {"c", MatrixJson(system.c)},
          {"d", system.d}};
}

}  // namespace foid
