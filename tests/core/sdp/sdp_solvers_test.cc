#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/sdp/csdp_solver.h"
#include "core/sdp/dsdp_solver.h"
#include "core/sdp/semidefinite_program.h"
#include "tests/support/temp_directory.h"

namespace foid {
namespace {

// The upper-triangle entries of a full symmetric matrix (an off-diagonal entry stands for
// both halves, so ⟨A, X⟩ = Σ_ij M_ij X_ij).
void AppendSymmetric(int block, const Eigen::MatrixXd& matrix, std::vector<SdpEntry>& entries) {
  for (int column = 0; column < matrix.cols(); ++column) {
    for (int row = 0; row <= column; ++row) {
      if (matrix(row, column) != 0.0) entries.push_back({block, row, column, matrix(row, column)});
    }
  }
}

void AppendDiagonal(int block, const Eigen::VectorXd& diagonal, std::vector<SdpEntry>& entries) {
  for (int i = 0; i < diagonal.size(); ++i) {
    if (diagonal(i) != 0.0) entries.push_back({block, i, i, diagonal(i)});
  }
}

// ⟨A, X⟩ computed independently of the library, from dense blocks.
double Inner(const SemidefiniteProgram& problem, const std::vector<SdpEntry>& entries,
             const std::vector<Eigen::MatrixXd>& x) {
  double sum = 0.0;
  for (const SdpEntry& e : entries) {
    const Eigen::MatrixXd& block = x[static_cast<std::size_t>(e.block)];
    if (problem.diagonal_blocks[static_cast<std::size_t>(e.block)]) {
      sum += e.value * block(e.row, 0);
    } else {
      const double transpose = e.row == e.column ? 0.0 : block(e.column, e.row);
      sum += e.value * (block(e.row, e.column) + transpose);
    }
  }
  return sum;
}

// Smallest eigenvalue over all blocks (diagonal blocks: smallest entry).
double MinEigenvalue(const SemidefiniteProgram& problem, const std::vector<Eigen::MatrixXd>& m) {
  double smallest = INFINITY;
  for (std::size_t j = 0; j < m.size(); ++j) {
    smallest = std::min(smallest, problem.diagonal_blocks[j]
                                      ? m[j].minCoeff()
                                      : Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m[j])
                                            .eigenvalues()
                                            .minCoeff());
  }
  return smallest;
}

// (e): the returned point is primal feasible and its dual slack is PSD.
void ExpectFeasiblePoint(const SemidefiniteProgram& problem, const SdpSolution& solution) {
  ASSERT_EQ(solution.x.size(), problem.block_sizes.size());
  ASSERT_EQ(solution.s.size(), problem.block_sizes.size());
  for (std::size_t i = 0; i < problem.constraints.size(); ++i) {
    EXPECT_NEAR(Inner(problem, problem.constraints[i], solution.x), problem.rhs[i],
                1e-7 * (1.0 + std::abs(problem.rhs[i])))
        << "constraint " << i;
  }
  EXPECT_GE(MinEigenvalue(problem, solution.x), -1e-8);
  // S is recomputed as C − Σ y_i A_i. DSDP keeps it inside the cone by construction; CSDP
  // is an infeasible-start method whose S is PSD only up to its dual residual, which it
  // bounds by atytol = 1e-8 relative to 1 + ‖C‖_F. The bound scales the same way.
  double c_norm_squared = 0.0;
  for (const SdpEntry& e : problem.objective) {
    c_norm_squared += (e.row == e.column ? 1.0 : 2.0) * e.value * e.value;
  }
  EXPECT_GE(MinEigenvalue(problem, solution.s), -1e-8 * (1.0 + std::sqrt(c_norm_squared)));
}

// (f): every solve in this file runs under this wrapper, which requires silence on stdout.
SdpSolution SolveSilently(const SdpSolver& solver, const SemidefiniteProgram& problem) {
  testing::internal::CaptureStdout();
  SdpSolution solution = solver.Solve(problem);
  std::fflush(stdout);  // C stdio buffers: flush before the capture ends
  const std::string printed = testing::internal::GetCapturedStdout();
  EXPECT_EQ(printed, "") << solver.name() << " printed to stdout";
  return solution;
}

// (a) min ⟨C, X⟩ s.t. tr X = 1, X ⪰ 0 is λ_min(C), attained at X = q qᵀ, with y = λ_min.
// C = Q diag(1, 2, 3.5, 5) Qᵀ with a Householder Q, so that every off-diagonal is non-zero.
struct MinEigenvalueProblem {
  SemidefiniteProgram problem;
  Eigen::Vector4d eigenvector;
  MinEigenvalueProblem() {
    const Eigen::Vector4d v(1.0, -2.0, 0.5, 1.5);
    const Eigen::Matrix4d q =
        Eigen::Matrix4d::Identity() - 2.0 * v * v.transpose() / v.squaredNorm();
    const Eigen::Matrix4d c = q * Eigen::Vector4d(1.0, 2.0, 3.5, 5.0).asDiagonal() * q.transpose();
    eigenvector = q.col(0);
    const int block = problem.AddBlock(4);
    AppendSymmetric(block, c, problem.objective);
    std::vector<SdpEntry> trace;
    AppendSymmetric(block, Eigen::Matrix4d::Identity(), trace);
    problem.AddConstraint(trace, 1.0);
  }
};

// (b) LP and SDP blocks mixed: min x1 + tr X + 3 x2 + x3 subject to x1 + X11 = 1,
// X12 = 0.3 (entry 0.5: it counts twice), x2 + 2 x3 = 4. By hand: X = [[1, .3], [.3, .09]],
// x1 = 0, x2 = 0, x3 = 2, optimum 3.09; dual y = (0.91, 0.6, 0.5).
SemidefiniteProgram MixedProblem() {
  SemidefiniteProgram problem;
  const int lp1 = problem.AddBlock(1, true);
  const int sdp = problem.AddBlock(2);
  const int lp2 = problem.AddBlock(2, true);
  problem.objective = {{lp1, 0, 0, 1.0}, {sdp, 0, 0, 1.0}, {sdp, 1, 1, 1.0},
                       {lp2, 0, 0, 3.0}, {lp2, 1, 1, 1.0}};
  problem.AddConstraint({{lp1, 0, 0, 1.0}, {sdp, 0, 0, 1.0}}, 1.0);
  problem.AddConstraint({{sdp, 0, 1, 0.5}}, 0.3);
  problem.AddConstraint({{lp2, 0, 0, 1.0}, {lp2, 1, 1, 2.0}}, 4.0);
  return problem;
}

// (d) Blocks 5, 3 and LP 4, six constraints, built around a strictly feasible primal X0 and
// dual (y0, S0 ≻ 0), so that the problem is feasible and bounded.
SemidefiniteProgram RandomProblem(unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  const auto random_matrix = [&](int rows, int cols) {
    Eigen::MatrixXd m(rows, cols);
    for (int i = 0; i < m.size(); ++i) m.data()[i] = normal(generator);
    return m;
  };
  const auto positive_definite = [&](int size) {
    const Eigen::MatrixXd b = random_matrix(size, size);
    return Eigen::MatrixXd(b * b.transpose() + Eigen::MatrixXd::Identity(size, size));
  };
  SemidefiniteProgram problem;
  const std::vector<int> sizes = {5, 3, 4};
  for (int j = 0; j < 3; ++j) problem.AddBlock(sizes[static_cast<std::size_t>(j)], j == 2);
  const std::vector<Eigen::MatrixXd> x0 = {positive_definite(5), positive_definite(3),
                                           random_matrix(4, 1).cwiseAbs().array() + 0.5};
  std::vector<Eigen::MatrixXd> c = {positive_definite(5), positive_definite(3),
                                    random_matrix(4, 1).cwiseAbs().array() + 0.5};
  for (int i = 0; i < 6; ++i) {
    std::vector<SdpEntry> a;
    const double y0 = normal(generator);
    for (int j = 0; j < 2; ++j) {
      const Eigen::MatrixXd half = random_matrix(sizes[static_cast<std::size_t>(j)],
                                                 sizes[static_cast<std::size_t>(j)]);
      const Eigen::MatrixXd symmetric = half + half.transpose();
      AppendSymmetric(j, symmetric, a);
      c[static_cast<std::size_t>(j)] += y0 * symmetric;
    }
    const Eigen::VectorXd diagonal = random_matrix(4, 1);
    AppendDiagonal(2, diagonal, a);
    c[2] += y0 * diagonal;
    problem.AddConstraint(a, 0.0);
    problem.rhs.back() = Inner(problem, problem.constraints.back(), x0);
  }
  AppendSymmetric(0, c[0], problem.objective);
  AppendSymmetric(1, c[1], problem.objective);
  AppendDiagonal(2, c[2], problem.objective);
  return problem;
}

struct Dsdp {
  static std::unique_ptr<SdpSolver> Make(const SdpSolverOptions& options = {}) {
    return MakeDsdpSolver(options);
  }
};
struct Csdp {
  static std::unique_ptr<SdpSolver> Make(const SdpSolverOptions& options = {}) {
    return MakeCsdpSolver(options);
  }
};

template <typename Backend>
class SdpSolversTest : public testing::Test {};
using Backends = testing::Types<Dsdp, Csdp>;
TYPED_TEST_SUITE(SdpSolversTest, Backends);

TYPED_TEST(SdpSolversTest, MinEigenvalueWithFactorTwoOffDiagonals) {
  const MinEigenvalueProblem fixture;
  const SdpSolution solution = SolveSilently(*TypeParam::Make(), fixture.problem);
  ASSERT_EQ(solution.status, SdpStatus::kOptimal) << solution.message;
  EXPECT_NEAR(solution.primal_objective, 1.0, 1e-7);
  EXPECT_NEAR(solution.dual_objective, 1.0, 1e-7);
  ASSERT_EQ(solution.y.size(), 1);
  EXPECT_NEAR(solution.y(0), 1.0, 1e-7);
  const Eigen::Matrix4d expected = fixture.eigenvector * fixture.eigenvector.transpose();
  EXPECT_LT((solution.x[0] - expected).cwiseAbs().maxCoeff(), 1e-6) << solution.x[0];
  ExpectFeasiblePoint(fixture.problem, solution);
}

TYPED_TEST(SdpSolversTest, MixedLinearAndSemidefiniteBlocks) {
  const SemidefiniteProgram problem = MixedProblem();
  const SdpSolution solution = SolveSilently(*TypeParam::Make(), problem);
  ASSERT_EQ(solution.status, SdpStatus::kOptimal) << solution.message;
  EXPECT_NEAR(solution.primal_objective, 3.09, 1e-7);
  EXPECT_NEAR(solution.dual_objective, 3.09, 1e-7);
  ASSERT_EQ(solution.y.size(), 3);
  EXPECT_NEAR(solution.y(0), 0.91, 1e-6);
  EXPECT_NEAR(solution.y(1), 0.6, 1e-6);
  EXPECT_NEAR(solution.y(2), 0.5, 1e-6);
  EXPECT_NEAR(solution.x[0](0, 0), 0.0, 1e-6);
  EXPECT_NEAR(solution.x[1](0, 0), 1.0, 1e-6);
  EXPECT_NEAR(solution.x[1](0, 1), 0.3, 1e-6);
  EXPECT_NEAR(solution.x[1](1, 1), 0.09, 1e-6);
  EXPECT_NEAR(solution.x[2](0, 0), 0.0, 1e-6);
  EXPECT_NEAR(solution.x[2](1, 0), 2.0, 1e-6);
  ExpectFeasiblePoint(problem, solution);
}

TYPED_TEST(SdpSolversTest, DuplicateEntriesAreSummed) {
  SemidefiniteProgram problem = MixedProblem();
  problem.constraints[1] = {{1, 0, 1, 0.25}, {1, 0, 1, 0.25}};  // 0.25 + 0.25 = 0.5
  const SdpSolution solution = SolveSilently(*TypeParam::Make(), problem);
  ASSERT_EQ(solution.status, SdpStatus::kOptimal) << solution.message;
  EXPECT_NEAR(solution.primal_objective, 3.09, 1e-7);
}

TYPED_TEST(SdpSolversTest, PrimalInfeasibleIsAnOutcome) {
  SemidefiniteProgram problem;  // tr X = −1 has no X ⪰ 0
  const int block = problem.AddBlock(3);
  AppendSymmetric(block, Eigen::Matrix3d::Identity(), problem.objective);
  problem.AddConstraint({{block, 0, 0, 1.0}, {block, 1, 1, 1.0}, {block, 2, 2, 1.0}}, -1.0);
  const SdpSolution solution = SolveSilently(*TypeParam::Make(), problem);
  EXPECT_NE(solution.status, SdpStatus::kOptimal) << solution.message;
  EXPECT_EQ(solution.status, SdpStatus::kPrimalInfeasible) << solution.message;
}

TYPED_TEST(SdpSolversTest, PrimalUnboundedIsAnOutcome) {
  SemidefiniteProgram problem;  // min −2 X12 s.t. X11 = 1: X12 = √X22 grows without bound
  const int block = problem.AddBlock(2);
  problem.objective = {{block, 0, 1, -1.0}};
  problem.AddConstraint({{block, 0, 0, 1.0}}, 1.0);
  const SdpSolution solution = SolveSilently(*TypeParam::Make(), problem);
  // DSDP detects it. CSDP claims success on a point with |y| ~ 3e10 and a relative gap of
  // 0.3 (its dual residual test is relative); Solve's gap check downgrades that claim.
  EXPECT_TRUE(solution.status == SdpStatus::kDualInfeasible ||
              solution.status == SdpStatus::kInaccurate)
      << ToString(solution.status) << ": " << solution.message;
}

TYPED_TEST(SdpSolversTest, IterationCapIsAnOutcome) {
  const SdpSolution solution =
      SolveSilently(*TypeParam::Make({.gap_tolerance = 1e-9, .max_iterations = 2}),
                    RandomProblem(7));
  EXPECT_EQ(solution.status, SdpStatus::kMaxIterations) << solution.message;
  // The backend's own count: both stop when it reaches the cap (DSDP counts the iteration
  // it stops in, CSDP the iterations it started).
  EXPECT_GE(solution.iterations, 2) << solution.message;
  EXPECT_LE(solution.iterations, 3) << solution.message;
}

TYPED_TEST(SdpSolversTest, ReportsTheBackendsIterationCount) {
  // A converged solve takes some iterations, fewer than the cap, and a tighter tolerance
  // takes at least as many: the count is the backend's, not a constant.
  const SemidefiniteProgram problem = RandomProblem(20240611);
  const SdpSolution loose = SolveSilently(*TypeParam::Make({.gap_tolerance = 1e-3}), problem);
  const SdpSolution tight = SolveSilently(*TypeParam::Make({.gap_tolerance = 1e-9}), problem);
  EXPECT_GT(loose.iterations, 0);
  EXPECT_LT(tight.iterations, 500);
  EXPECT_GE(tight.iterations, loose.iterations);
}

TYPED_TEST(SdpSolversTest, AnotherStartingPointReachesTheSameOptimum) {
  const SemidefiniteProgram problem = RandomProblem(20240611);
  const SdpSolution own = SolveSilently(*TypeParam::Make(), problem);
  const SdpSolution other = SolveSilently(*TypeParam::Make({.initial_point_scale = 100.0}), problem);
  ASSERT_EQ(other.status, SdpStatus::kOptimal) << other.message;
  EXPECT_NEAR(other.primal_objective, own.primal_objective,
              1e-7 * (1.0 + std::abs(own.primal_objective)));
  ExpectFeasiblePoint(problem, other);
}

TYPED_TEST(SdpSolversTest, AnInfeasibilityClaimCarriesACheckableRay) {
  SemidefiniteProgram problem;  // tr X = −1 has no X ⪰ 0; y = −1 is an exact ray
  const int block = problem.AddBlock(3);
  AppendSymmetric(block, Eigen::Matrix3d::Identity(), problem.objective);
  problem.AddConstraint({{block, 0, 0, 1.0}, {block, 1, 1, 1.0}, {block, 2, 2, 1.0}}, -1.0);
  const SdpSolution solution = SolveSilently(*TypeParam::Make(), problem);
  ASSERT_EQ(solution.status, SdpStatus::kPrimalInfeasible) << solution.message;
  EXPECT_GE(InfeasibilityTraceBound(problem, solution.y), 1e6) << solution.y;
}

TYPED_TEST(SdpSolversTest, RandomProblemIsSolvedFeasibly) {
  const SemidefiniteProgram problem = RandomProblem(20240611);
  const SdpSolution solution = SolveSilently(*TypeParam::Make(), problem);
  ASSERT_EQ(solution.status, SdpStatus::kOptimal) << solution.message;
  EXPECT_NEAR(solution.primal_objective, solution.dual_objective,
              1e-7 * (1.0 + std::abs(solution.dual_objective)));
  ExpectFeasiblePoint(problem, solution);
}

TYPED_TEST(SdpSolversTest, RejectsBadOptions) {
  EXPECT_THROW(TypeParam::Make({.gap_tolerance = 0.0}), InvalidArgument);
  EXPECT_THROW(TypeParam::Make({.gap_tolerance = NAN}), InvalidArgument);
  EXPECT_THROW(TypeParam::Make({.feasibility_tolerance = 0.0}), InvalidArgument);
  EXPECT_THROW(TypeParam::Make({.feasibility_tolerance = INFINITY}), InvalidArgument);
  EXPECT_THROW(TypeParam::Make({.max_iterations = 0}), InvalidArgument);
  EXPECT_THROW(TypeParam::Make({.initial_point_scale = 0.0}), InvalidArgument);
}

// (d) The two backends agree on random feasible problems.
TEST(SdpSolvers, DsdpAndCsdpAgreeOnRandomProblems) {
  const auto dsdp = MakeDsdpSolver();
  const auto csdp = MakeCsdpSolver();
  for (const unsigned seed : {1u, 2u, 3u, 20240611u}) {
    const SemidefiniteProgram problem = RandomProblem(seed);
    const SdpSolution a = SolveSilently(*dsdp, problem);
    const SdpSolution b = SolveSilently(*csdp, problem);
    ASSERT_EQ(a.status, SdpStatus::kOptimal) << a.message;
    ASSERT_EQ(b.status, SdpStatus::kOptimal) << b.message;
    EXPECT_NEAR(a.primal_objective, b.primal_objective, 1e-6 * std::abs(b.primal_objective))
        << "seed " << seed;
    std::fprintf(stderr, "[ timing ] seed %u: dsdp %.3f ms (%d iterations), csdp %.3f ms, "
                 "relative difference %.1e\n", seed, 1e3 * a.seconds, a.iterations,
                 1e3 * b.seconds, std::abs(a.primal_objective / b.primal_objective - 1.0));
  }
}

// CSDP's easy_sdp would read ./param.csdp and print at its printlevel; ours must not.
TEST(SdpSolvers, CsdpIgnoresParamFileInWorkingDirectory) {
  const std::filesystem::path previous = std::filesystem::current_path();
  const test_support::TempDirectory directory("foid-sdp-test");
  std::ofstream(directory.File("param.csdp")) << "printlevel=3\nmaxiter=1\n";
  std::filesystem::current_path(directory.path());
  const SdpSolution solution = SolveSilently(*MakeCsdpSolver(), MixedProblem());
  std::filesystem::current_path(previous);
  EXPECT_EQ(solution.status, SdpStatus::kOptimal) << solution.message;
}

TEST(SdpSolvers, TheFarkasCheckBoundsTheTraceOfEveryFeasiblePoint) {
  // ⟨I, X⟩ = 1, X ⪰ 0 (3×3) is feasible; y = 1 gives bᵀy = 1, Σ y A = I, λ_max = 1: every
  // feasible X has tr X ≥ 1 (true: tr X = 1). Not a certificate of infeasibility.
  SemidefiniteProgram problem;
  const int block = problem.AddBlock(3);
  problem.AddConstraint({{block, 0, 0, 1.0}, {block, 1, 1, 1.0}, {block, 2, 2, 1.0}}, 1.0);
  EXPECT_DOUBLE_EQ(InfeasibilityTraceBound(problem, Eigen::VectorXd::Constant(1, 1.0)), 1.0);
  EXPECT_EQ(InfeasibilityTraceBound(problem, Eigen::VectorXd::Constant(1, -1.0)), 0.0);  // bᵀy < 0
  EXPECT_EQ(InfeasibilityTraceBound(problem, Eigen::VectorXd()), 0.0);  // wrong length
  // X11 = 1 and X11 = 2: y = (1, −1) gives Σ y A = 0 and bᵀy = −1; y = (−1, 1): bᵀy = 1
  // with Σ y A = 0, an exact certificate (+∞).
  SemidefiniteProgram contradiction;
  const int b = contradiction.AddBlock(2);
  contradiction.AddConstraint({{b, 0, 0, 1.0}}, 1.0);
  contradiction.AddConstraint({{b, 0, 0, 1.0}}, 2.0);
  EXPECT_EQ(InfeasibilityTraceBound(contradiction, Eigen::Vector2d(1.0, -1.0)), 0.0);
  EXPECT_TRUE(std::isinf(InfeasibilityTraceBound(contradiction, Eigen::Vector2d(-1.0, 1.0))));
}

TEST(SdpSolvers, StatusNames) {
  EXPECT_STREQ(ToString(SdpStatus::kOptimal), "optimal");
  EXPECT_STREQ(ToString(SdpStatus::kInaccurate), "inaccurate");
  EXPECT_STREQ(ToString(SdpStatus::kPrimalInfeasible), "primal-infeasible");
  EXPECT_STREQ(ToString(SdpStatus::kDualInfeasible), "dual-infeasible");
  EXPECT_STREQ(ToString(SdpStatus::kMaxIterations), "max-iterations");
  EXPECT_STREQ(ToString(SdpStatus::kNumericalError), "numerical-error");
}

// A malformed problem is a bug in the formulation code: it aborts, before any backend.
TEST(SdpSolversDeathTest, MalformedProblemAborts) {
  const auto solver = MakeDsdpSolver();
  SemidefiniteProgram lower_triangle = MixedProblem();
  lower_triangle.constraints[1] = {{1, 1, 0, 0.5}};
  EXPECT_DEATH(solver->Solve(lower_triangle), "");
  SemidefiniteProgram off_diagonal_in_lp = MixedProblem();
  off_diagonal_in_lp.constraints[2].push_back({2, 0, 1, 1.0});
  EXPECT_DEATH(solver->Solve(off_diagonal_in_lp), "");
  SemidefiniteProgram missing_rhs = MixedProblem();
  missing_rhs.rhs.pop_back();
  EXPECT_DEATH(solver->Solve(missing_rhs), "");
  SemidefiniteProgram no_constraints;
  no_constraints.AddBlock(2);
  EXPECT_DEATH(solver->Solve(no_constraints), "");
}

}  // namespace
}  // namespace foid
