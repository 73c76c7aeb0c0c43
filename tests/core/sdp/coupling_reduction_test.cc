// The coupling reduction (core/sdp/coupling_reduction.h) on a program shaped like a robust
// design's: many constraints whose parts on one dense block span few directions, each with a
// slack of its own. The checks use only the definitions: the rotated constraints are G times the
// given ones, G is orthogonal, y maps back by Gᵀ, and CSDP reaches the same optimum either way.
#include "core/sdp/coupling_reduction.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/sdp/csdp_solver.h"

namespace foid {
namespace {

constexpr int kBlock = 16;  // the dense block: large enough that CSDP takes the reduced program
constexpr int kDirections = 3;  // the independent matrices its constraints combine
constexpr int kCoupled = 12;  // constraints with a slack each, plus the trace row

Eigen::MatrixXd RandomSymmetric(std::mt19937& generator, int size) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(size, size);
  for (int i = 0; i < m.size(); ++i) m.data()[i] = normal(generator);
  return m + m.transpose();
}

void AppendUpper(int block, const Eigen::MatrixXd& matrix, double factor,
                 std::vector<SdpEntry>& entries) {
  for (int column = 0; column < matrix.cols(); ++column) {
    for (int row = 0; row <= column; ++row) {
      entries.push_back({block, row, column, factor * matrix(row, column)});
    }
  }
}

// ⟨A, X⟩ with an off-diagonal stored entry counted twice (semidefinite_program.h).
double Inner(const SemidefiniteProgram& problem, const std::vector<SdpEntry>& entries,
             const std::vector<Eigen::MatrixXd>& x) {
  double sum = 0.0;
  for (const SdpEntry& e : entries) {
    const Eigen::MatrixXd& block = x[static_cast<std::size_t>(e.block)];
    if (problem.diagonal_blocks[static_cast<std::size_t>(e.block)]) sum += e.value * block(e.row, 0);
    else sum += (e.row == e.column ? 1.0 : 2.0) * e.value * block(e.row, e.column);
  }
  return sum;
}

// minimize ⟨C, X⟩ + Σ s_j subject to ⟨Σ_l a_jl B_l, X⟩ − s_j = b_j (j < kCoupled),
// tr X = 1, X ⪰ 0, s ≥ 0; b from a strictly feasible X0, s0, and C ≻ 0 (y = 0 is strictly
// dual feasible), so the program is feasible and bounded.
SemidefiniteProgram ScenarioLikeProgram(unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(0.5, 1.5);
  SemidefiniteProgram problem;
  const int dense = problem.AddBlock(kBlock);
  const int slacks = problem.AddBlock(kCoupled, true);
  std::vector<Eigen::MatrixXd> directions;
  for (int l = 0; l < kDirections; ++l) directions.push_back(RandomSymmetric(generator, kBlock));
  const Eigen::MatrixXd half = RandomSymmetric(generator, kBlock);
  Eigen::MatrixXd x0 = half * half + Eigen::MatrixXd::Identity(kBlock, kBlock);
  x0 /= x0.trace();
  const std::vector<Eigen::MatrixXd> point = {x0, Eigen::VectorXd::Constant(kCoupled, 0.5)};
  for (int j = 0; j < kCoupled; ++j) {
    Eigen::MatrixXd combination = Eigen::MatrixXd::Zero(kBlock, kBlock);
    for (const Eigen::MatrixXd& direction : directions) combination += uniform(generator) * direction;
    std::vector<SdpEntry> row;
    AppendUpper(dense, combination, 1.0, row);
    row.push_back({slacks, j, j, -1.0});
    problem.AddConstraint(row, 0.0);
    problem.rhs.back() = Inner(problem, problem.constraints.back(), point);
  }
  std::vector<SdpEntry> trace;
  for (int i = 0; i < kBlock; ++i) trace.push_back({dense, i, i, 1.0});
  problem.AddConstraint(trace, 1.0);
  const Eigen::MatrixXd cost = RandomSymmetric(generator, kBlock);
  AppendUpper(dense, cost * cost + Eigen::MatrixXd::Identity(kBlock, kBlock), 1.0, problem.objective);
  for (int j = 0; j < kCoupled; ++j) problem.objective.push_back({slacks, j, j, 1.0});
  return problem;
}

TEST(CouplingReduction, LeavesAsManyConstraintsOnTheBlockAsItsEntriesHaveRank) {
  const SemidefiniteProgram problem = ScenarioLikeProgram(3);
  const CouplingReduction reduction = ReduceBlockCoupling(problem);
  EXPECT_EQ(reduction.block, 0);
  EXPECT_EQ(reduction.coupled_before, kCoupled + 1);
  EXPECT_EQ(reduction.coupled_after, kDirections + 1);  // the B_l and the identity
  int touching = 0;
  for (const std::vector<SdpEntry>& row : reduction.program.constraints) {
    for (const SdpEntry& e : row) {
      if (e.block == 0) { ++touching; break; }
    }
  }
  EXPECT_EQ(touching, kDirections + 1);
}

TEST(CouplingReduction, RotatedConstraintsAreAnOrthogonalCombinationOfTheGivenOnes) {
  const SemidefiniteProgram problem = ScenarioLikeProgram(5);
  const CouplingReduction reduction = ReduceBlockCoupling(problem);
  const Eigen::MatrixXd& g = reduction.rotation;
  ASSERT_EQ(g.rows(), kCoupled + 1);
  EXPECT_LT((g.transpose() * g - Eigen::MatrixXd::Identity(g.rows(), g.cols())).norm(), 1e-12);
  std::mt19937 generator(11);
  const std::vector<Eigen::MatrixXd> x = {RandomSymmetric(generator, kBlock),
                                          Eigen::VectorXd::LinSpaced(kCoupled, 1.0, 2.0)};
  Eigen::VectorXd given(g.rows());
  Eigen::VectorXd rotated(g.rows());
  Eigen::VectorXd given_rhs(g.rows());
  Eigen::VectorXd rotated_rhs(g.rows());
  for (Eigen::Index i = 0; i < g.rows(); ++i) {
    const auto index = static_cast<std::size_t>(reduction.rotated[static_cast<std::size_t>(i)]);
    given(i) = Inner(problem, problem.constraints[index], x);
    rotated(i) = Inner(problem, reduction.program.constraints[index], x);
    given_rhs(i) = problem.rhs[index];
    rotated_rhs(i) = reduction.program.rhs[index];
  }
  EXPECT_LT((rotated - g * given).norm(), 1e-10 * given.norm());
  EXPECT_LT((rotated_rhs - g * given_rhs).norm(), 1e-12 * given_rhs.norm());
  // y maps back so that bᵀy = b'ᵀy'.
  const Eigen::VectorXd y_reduced = Eigen::VectorXd::LinSpaced(g.rows(), -1.0, 1.0);
  const Eigen::VectorXd y = reduction.OriginalDual(y_reduced);
  EXPECT_NEAR(given_rhs.dot(y), rotated_rhs.dot(y_reduced), 1e-12);
}

TEST(CouplingReduction, CsdpReachesTheSameOptimumWithAndWithoutIt) {
  const SemidefiniteProgram problem = ScenarioLikeProgram(7);
  SdpSolverOptions unreduced;
  unreduced.reduce_block_coupling = false;
  const SdpSolution plain = MakeCsdpSolver(unreduced)->Solve(problem);
  const SdpSolution reduced = MakeCsdpSolver()->Solve(problem);
  ASSERT_EQ(plain.status, SdpStatus::kOptimal) << plain.message;
  ASSERT_EQ(reduced.status, SdpStatus::kOptimal) << reduced.message;
  // Solve recomputes both objectives from the returned X and y on the program given, so a
  // wrongly mapped y would show here as a gap.
  const double scale = 1.0 + std::abs(plain.primal_objective);
  EXPECT_NEAR(reduced.primal_objective, plain.primal_objective, 1e-7 * scale);
  EXPECT_NEAR(reduced.dual_objective, reduced.primal_objective, 1e-7 * scale);
  EXPECT_LT(reduced.primal_residual, 1e-7);
}

TEST(CouplingReduction, AProgramWithIndependentConstraintsIsLeftAsItIs) {
  std::mt19937 generator(13);
  SemidefiniteProgram problem;
  const int dense = problem.AddBlock(4);
  for (int j = 0; j < 3; ++j) {
    std::vector<SdpEntry> row;
    AppendUpper(dense, RandomSymmetric(generator, 4), 1.0, row);
    problem.AddConstraint(row, 1.0);
  }
  const CouplingReduction reduction = ReduceBlockCoupling(problem);
  EXPECT_EQ(reduction.rotation.size(), 0);
  EXPECT_EQ(reduction.coupled_after, 3);
  ASSERT_EQ(reduction.program.constraints.size(), problem.constraints.size());
  EXPECT_EQ(reduction.program.constraints[1].size(), problem.constraints[1].size());
  EXPECT_EQ(reduction.program.rhs, problem.rhs);
}

}  // namespace
}  // namespace foid
