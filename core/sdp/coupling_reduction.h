#pragma once

#include <vector>

#include <Eigen/Dense>

#include "core/sdp/semidefinite_program.h"

namespace foid {

/// An equivalent program in which fewer constraints touch the largest dense block.
///
/// Let J be the constraints with entries in that block (of size n) and W the |J| × n(n+1)/2
/// matrix of those entries. Any invertible G gives the same feasible set and objective with
/// A'_J = G A_J, b'_J = G b_J, and the dual y_J = Gᵀ y'_J (Σ y_i A_i = Σ y'_i A'_i and bᵀy =
/// b'ᵀy'). With G = Qᵀ from the column-pivoted QR factorization W P = Q R, the rows of G W
/// beyond the rank r of W are zero, so only r constraints of the new program touch the block;
/// the others touch only the rest. An interior-point method's Schur complement costs about one
/// product with the block per constraint touching it (CSDP: two n × n matrix products), so this
/// is what a robust design gains: each scenario adds n_θ(n_θ + 1)/2 constraints on the Gram
/// block, but they are linear functionals of the spectrum c (m numbers), so at most m of them
/// are independent (docs/methods.md, Robust design). G is orthogonal, so ‖A'‖ and ‖b'‖ are
/// those of the program given, as are the backends' relative infeasibilities.
///
/// The rank is the number of diagonal entries of R above `relative_tolerance` times the largest
/// (Eigen's ColPivHouseholderQR threshold); the rows beyond it lose their entries in the block,
/// a change of the data of about that relative size, far below the solvers' 1e-8.
struct CouplingReduction {
  SemidefiniteProgram program;  ///< The equivalent program (the given one when not reduced).
  std::vector<int> rotated;     ///< J: the constraints the rotation mixes, in order.
  Eigen::MatrixXd rotation;     ///< G, |J| × |J|, orthogonal; empty when nothing was reduced.
  int block = -1;               ///< The block whose coupling was reduced.
  int coupled_before = 0;       ///< |J|
  int coupled_after = 0;        ///< r

  /// y of the program given from y' of `program`: y_J = Gᵀ y'_J, the rest unchanged.
  Eigen::VectorXd OriginalDual(const Eigen::VectorXd& reduced_dual) const;
};

/// Reduces the coupling of the largest non-diagonal block of a program that Solve has
/// validated. Returns the program unchanged (rotation empty) unless the rank of the block's
/// constraint entries is below the number of constraints touching it.
CouplingReduction ReduceBlockCoupling(const SemidefiniteProgram& problem,
                                      double relative_tolerance = 1e-13);

}  // namespace foid
