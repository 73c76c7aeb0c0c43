#include "core/sdp/coupling_reduction.h"

#include <algorithm>
#include <cstddef>
#include <map>
#include <utility>

namespace foid {
namespace {

// The largest non-diagonal block, -1 if there is none.
int LargestDenseBlock(const SemidefiniteProgram& problem) {
  int largest = -1;
  for (std::size_t j = 0; j < problem.block_sizes.size(); ++j) {
    if (problem.diagonal_blocks[j]) continue;
    if (largest < 0 ||
        problem.block_sizes[j] > problem.block_sizes[static_cast<std::size_t>(largest)]) {
      largest = static_cast<int>(j);
    }
  }
  return largest;
}

bool Touches(const std::vector<SdpEntry>& constraint, int block) {
  for (const SdpEntry& entry : constraint) {
    if (entry.block == block && entry.value != 0.0) return true;
  }
  return false;
}

using EntryKey = std::pair<int, std::pair<int, int>>;  // (block, (row, column)), row ≤ column

EntryKey KeyOf(const SdpEntry& entry) {
  return {entry.block, {std::min(entry.row, entry.column), std::max(entry.row, entry.column)}};
}

}  // namespace

Eigen::VectorXd CouplingReduction::OriginalDual(const Eigen::VectorXd& reduced_dual) const {
  if (rotation.size() == 0 ||
      reduced_dual.size() != static_cast<Eigen::Index>(program.rhs.size())) {
    return reduced_dual;
  }
  Eigen::VectorXd rotated_part(static_cast<Eigen::Index>(rotated.size()));
  for (std::size_t i = 0; i < rotated.size(); ++i) {
    rotated_part(static_cast<Eigen::Index>(i)) = reduced_dual(rotated[i]);
  }
  const Eigen::VectorXd original_part = rotation.transpose() * rotated_part;
  Eigen::VectorXd y = reduced_dual;
  for (std::size_t i = 0; i < rotated.size(); ++i) {
    y(rotated[i]) = original_part(static_cast<Eigen::Index>(i));
  }
  return y;
}

CouplingReduction ReduceBlockCoupling(const SemidefiniteProgram& problem,
                                      double relative_tolerance) {
  CouplingReduction reduction;
  reduction.block = LargestDenseBlock(problem);
  for (std::size_t i = 0; i < problem.constraints.size(); ++i) {
    if (reduction.block >= 0 && Touches(problem.constraints[i], reduction.block)) {
      reduction.rotated.push_back(static_cast<int>(i));
    }
  }
  const auto coupled = static_cast<Eigen::Index>(reduction.rotated.size());
  reduction.coupled_before = reduction.coupled_after = static_cast<int>(coupled);
  if (coupled < 2) {
    reduction.program = problem;
    return reduction;
  }
  // Wᵀ: one column per coupled constraint, one row per upper-triangle position of the block.
  const int n = problem.block_sizes[static_cast<std::size_t>(reduction.block)];
  const auto positions = static_cast<Eigen::Index>(n) * (n + 1) / 2;
  auto position = [](int row, int column) {
    if (row > column) std::swap(row, column);
    return static_cast<Eigen::Index>(column) * (column + 1) / 2 + row;  // packed upper triangle
  };
  Eigen::MatrixXd entries_t = Eigen::MatrixXd::Zero(positions, coupled);
  for (Eigen::Index j = 0; j < coupled; ++j) {
    const auto original = static_cast<std::size_t>(reduction.rotated[j]);
    for (const SdpEntry& entry : problem.constraints[original]) {
      if (entry.block != reduction.block) continue;
      entries_t(position(entry.row, entry.column), j) += entry.value;
    }
  }
  // Column-pivoted Householder QR of W: Qᵀ W = R P with rows r … |J| of R below the
  // threshold, so G = Qᵀ (orthogonal) leaves r constraints on the block. Column pivoting
  // makes the diagonal of R reveal the rank (Golub & Van Loan, Matrix Computations, §5.4.2).
  const Eigen::MatrixXd entries = entries_t.transpose();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(entries.rows(), entries.cols());
  qr.setThreshold(relative_tolerance);
  qr.compute(entries);
  const Eigen::Index rank = qr.rank();
  if (rank == coupled) {
    reduction.program = problem;
    return reduction;
  }
  reduction.rotation = Eigen::MatrixXd(qr.householderQ()).transpose();  // G = Qᵀ
  reduction.coupled_after = static_cast<int>(rank);
  const Eigen::MatrixXd rotated_entries_t = entries_t * reduction.rotation.transpose();  // (G W)ᵀ

  reduction.program.block_sizes = problem.block_sizes;
  reduction.program.diagonal_blocks = problem.diagonal_blocks;
  reduction.program.objective = problem.objective;
  reduction.program.constraints = problem.constraints;
  reduction.program.rhs = problem.rhs;
  // The entries outside the block, one column per distinct position: G times them is the
  // outside part of every rotated row at once.
  std::map<EntryKey, Eigen::Index> outside_index;
  for (const int i : reduction.rotated) {
    for (const SdpEntry& entry : problem.constraints[static_cast<std::size_t>(i)]) {
      if (entry.block != reduction.block) outside_index.emplace(KeyOf(entry), 0);
    }
  }
  std::vector<EntryKey> outside_keys;
  for (auto& [key, index] : outside_index) {
    index = static_cast<Eigen::Index>(outside_keys.size());
    outside_keys.push_back(key);
  }
  Eigen::MatrixXd outside =
      Eigen::MatrixXd::Zero(coupled, static_cast<Eigen::Index>(outside_keys.size()));
  Eigen::VectorXd rhs(coupled);
  for (Eigen::Index j = 0; j < coupled; ++j) {
    const auto original = static_cast<std::size_t>(reduction.rotated[j]);
    rhs(j) = problem.rhs[original];
    for (const SdpEntry& entry : problem.constraints[original]) {
      if (entry.block != reduction.block) outside(j, outside_index.at(KeyOf(entry))) += entry.value;
    }
  }
  const Eigen::MatrixXd rotated_outside = reduction.rotation * outside;
  const Eigen::VectorXd rotated_rhs = reduction.rotation * rhs;
  for (Eigen::Index i = 0; i < coupled; ++i) {
    std::vector<SdpEntry> row;
    if (i < rank) {
      for (int column = 0; column < n; ++column) {
        for (int row_index = 0; row_index <= column; ++row_index) {
          const double value = rotated_entries_t(position(row_index, column), i);
          if (value != 0.0) row.push_back({reduction.block, row_index, column, value});
        }
      }
    }
    for (std::size_t e = 0; e < outside_keys.size(); ++e) {
      const double value = rotated_outside(i, static_cast<Eigen::Index>(e));
      const EntryKey& key = outside_keys[e];
      if (value != 0.0) row.push_back({key.first, key.second.first, key.second.second, value});
    }
    // A row left with no entries was a dependent constraint of the program given; it stays
    // the backend's to report, unreduced.
    if (row.empty()) return CouplingReduction{problem, reduction.rotated, {}, reduction.block,
                                              reduction.coupled_before, reduction.coupled_before};
    const auto target = static_cast<std::size_t>(reduction.rotated[i]);
    reduction.program.constraints[target] = std::move(row);
    reduction.program.rhs[target] = rotated_rhs(i);
  }
  return reduction;
}

}  // namespace foid
