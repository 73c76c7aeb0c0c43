#include "core/sdp/semidefinite_program.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/Eigenvalues>

#include "core/invalid_argument.h"
#include "core/invariant.h"

namespace foid {
namespace {

// A malformed problem can only come from the formulation code in foid, never from a
// user's spec, so each check below is an invariant: abort (naming it) rather than throw.

void ValidateEntries(const SemidefiniteProgram& problem, const std::vector<SdpEntry>& entries) {
  const int block_count = static_cast<int>(problem.block_sizes.size());
  for (const SdpEntry& entry : entries) {
    FOID_INVARIANT(entry.block >= 0 && entry.block < block_count);
    const int size = problem.block_sizes[static_cast<std::size_t>(entry.block)];
    FOID_INVARIANT(entry.row >= 0 && entry.row <= entry.column && entry.column < size);
    FOID_INVARIANT(!problem.diagonal_blocks[static_cast<std::size_t>(entry.block)] ||
          entry.row == entry.column);
    FOID_INVARIANT(std::isfinite(entry.value));
  }
}

void Validate(const SemidefiniteProgram& problem) {
  FOID_INVARIANT(!problem.block_sizes.empty());
  FOID_INVARIANT(problem.diagonal_blocks.size() == problem.block_sizes.size());
  for (const int size : problem.block_sizes) FOID_INVARIANT(size >= 1);
  FOID_INVARIANT(!problem.constraints.empty());
  FOID_INVARIANT(problem.rhs.size() == problem.constraints.size());
  for (const double value : problem.rhs) FOID_INVARIANT(std::isfinite(value));
  ValidateEntries(problem, problem.objective);
  for (const std::vector<SdpEntry>& constraint : problem.constraints) {
    ValidateEntries(problem, constraint);
  }
}

// Adds scale·A to the dense blocks, mirroring off-diagonal entries (an upper-triangle
// entry stands for both halves of the symmetric matrix).
void AddScaled(const SemidefiniteProgram& problem, const std::vector<SdpEntry>& entries,
               double scale, std::vector<Eigen::MatrixXd>& blocks) {
  for (const SdpEntry& entry : entries) {
    Eigen::MatrixXd& block = blocks[static_cast<std::size_t>(entry.block)];
    if (problem.diagonal_blocks[static_cast<std::size_t>(entry.block)]) {
      block(entry.row, 0) += scale * entry.value;
      continue;
    }
    block(entry.row, entry.column) += scale * entry.value;
    if (entry.row != entry.column) block(entry.column, entry.row) += scale * entry.value;
  }
}

// ⟨A, X⟩ over the stored upper triangle: each off-diagonal entry counts twice.
double InnerProduct(const SemidefiniteProgram& problem, const std::vector<SdpEntry>& entries,
                    const std::vector<Eigen::MatrixXd>& x) {
  double sum = 0.0;
  for (const SdpEntry& entry : entries) {
    const Eigen::MatrixXd& block = x[static_cast<std::size_t>(entry.block)];
    if (problem.diagonal_blocks[static_cast<std::size_t>(entry.block)]) {
      sum += entry.value * block(entry.row, 0);
    } else {
      sum += (entry.row == entry.column ? 1.0 : 2.0) * entry.value *
             block(entry.row, entry.column);
    }
  }
  return sum;
}

bool HasLayout(const SemidefiniteProgram& problem, const std::vector<Eigen::MatrixXd>& blocks) {
  if (blocks.size() != problem.block_sizes.size()) return false;
  for (std::size_t j = 0; j < blocks.size(); ++j) {
    const int size = problem.block_sizes[j];
    if (blocks[j].rows() != size || blocks[j].cols() != (problem.diagonal_blocks[j] ? 1 : size)) {
      return false;
    }
  }
  return true;
}

// Objectives and the dual slack are recomputed from the returned X and y here, once for
// every backend: the backends' own values differ in sign conventions and scaling, and a
// reported objective must be the objective of the reported point.
void CompleteFromPoint(const SemidefiniteProgram& problem, SdpSolution& solution) {
  if (!HasLayout(problem, solution.x) ||
      solution.y.size() != static_cast<Eigen::Index>(problem.constraints.size())) {
    return;
  }
  solution.primal_objective = InnerProduct(problem, problem.objective, solution.x);
  solution.dual_objective = 0.0;
  solution.s.clear();
  for (std::size_t j = 0; j < problem.block_sizes.size(); ++j) {
    const int size = problem.block_sizes[j];
    solution.s.push_back(Eigen::MatrixXd::Zero(size, problem.diagonal_blocks[j] ? 1 : size));
  }
  AddScaled(problem, problem.objective, 1.0, solution.s);
  for (std::size_t i = 0; i < problem.constraints.size(); ++i) {
    const double y = solution.y(static_cast<Eigen::Index>(i));
    solution.dual_objective += problem.rhs[i] * y;
    AddScaled(problem, problem.constraints[i], -y, solution.s);
  }
}

// Backends have been seen to report success on points far from optimal (CSDP on a primal
// unbounded problem; CSDP on unscaled design problems, docs/design.md §5). A claimed optimum
// whose own gap or primal residual is this large, relative to the data, is downgraded.
constexpr double kOptimalitySanityTolerance = 1e-5;

void ComputePrimalResidual(const SemidefiniteProgram& problem, SdpSolution& solution) {
  if (solution.x.empty()) return;
  double residual = 0.0;
  for (std::size_t i = 0; i < problem.constraints.size(); ++i) {
    const double ax = InnerProduct(problem, problem.constraints[i], solution.x);
    residual = std::max(residual, std::abs(ax - problem.rhs[i]) / (1.0 + std::abs(problem.rhs[i])));
  }
  solution.primal_residual = residual;
}

void CheckClaimedOptimum(SdpSolution& solution) {
  if (solution.status != SdpStatus::kOptimal) return;
  if (solution.x.empty() || solution.s.empty()) {  // no readable point: not an optimum
    solution.status = SdpStatus::kNumericalError;
    solution.message += "; no primal-dual point returned";
    return;
  }
  const double p = solution.primal_objective;
  const double d = solution.dual_objective;
  const double relative_gap = std::abs(p - d) / (1.0 + std::abs(p) + std::abs(d));
  const double residual = solution.primal_residual;
  if (relative_gap > kOptimalitySanityTolerance || residual > kOptimalitySanityTolerance ||
      !std::isfinite(relative_gap) || !std::isfinite(residual)) {
    solution.status = SdpStatus::kInaccurate;
    solution.message += "; claimed optimum rejected: relative gap " + FormatValue(relative_gap) +
                        ", relative primal residual " + FormatValue(residual);
  }
}

}  // namespace

int SemidefiniteProgram::AddBlock(int size, bool diagonal) {
  block_sizes.push_back(size);
  diagonal_blocks.push_back(diagonal);
  return static_cast<int>(block_sizes.size()) - 1;
}

int SemidefiniteProgram::AddConstraint(std::vector<SdpEntry> entries, double rhs_value) {
  constraints.push_back(std::move(entries));
  rhs.push_back(rhs_value);
  return static_cast<int>(constraints.size()) - 1;
}

const char* ToString(SdpStatus status) {
  switch (status) {
    case SdpStatus::kOptimal: return "optimal";
    case SdpStatus::kInaccurate: return "inaccurate";
    case SdpStatus::kPrimalInfeasible: return "primal-infeasible";
    case SdpStatus::kDualInfeasible: return "dual-infeasible";
    case SdpStatus::kMaxIterations: return "max-iterations";
    case SdpStatus::kNumericalError: return "numerical-error";
  }
  FOID_UNREACHABLE("an SdpStatus outside the enum");
}

SdpSolution SdpSolver::Solve(const SemidefiniteProgram& problem) const {
  Validate(problem);
  SdpSolution solution = DoSolve(problem);
  CompleteFromPoint(problem, solution);
  ComputePrimalResidual(problem, solution);
  CheckClaimedOptimum(solution);
  return solution;
}

double InfeasibilityTraceBound(const SemidefiniteProgram& problem, const Eigen::VectorXd& y) {
  if (y.size() != static_cast<Eigen::Index>(problem.constraints.size())) return 0.0;
  double evidence = 0.0;  // bᵀy
  std::vector<Eigen::MatrixXd> combination;  // Σ y_i A_i
  for (std::size_t j = 0; j < problem.block_sizes.size(); ++j) {
    const int size = problem.block_sizes[j];
    combination.push_back(Eigen::MatrixXd::Zero(size, problem.diagonal_blocks[j] ? 1 : size));
  }
  for (std::size_t i = 0; i < problem.constraints.size(); ++i) {
    const double weight = y(static_cast<Eigen::Index>(i));
    evidence += problem.rhs[i] * weight;
    AddScaled(problem, problem.constraints[i], weight, combination);
  }
  if (!(evidence > 0.0) || !std::isfinite(evidence)) return 0.0;
  double largest = 0.0;
  for (std::size_t j = 0; j < combination.size(); ++j) {
    const double block_largest =
        problem.diagonal_blocks[j]
            ? combination[j].maxCoeff()
            : Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(combination[j],
                                                             Eigen::EigenvaluesOnly)
                  .eigenvalues()
                  .maxCoeff();
    largest = std::max(largest, block_largest);
  }
  if (!std::isfinite(largest)) return 0.0;
  return largest > 0.0 ? evidence / largest : std::numeric_limits<double>::infinity();
}

void ValidateSdpSolverOptions(const SdpSolverOptions& options) {
  RequireFinite(options.initial_point_scale, "solver.initial_point_scale");
  Require(options.initial_point_scale > 0.0, "solver.initial_point_scale",
          "must be > 0 (got " + FormatValue(options.initial_point_scale) + ")");
  RequireFinite(options.feasibility_tolerance, "solver.feasibility_tolerance");
  Require(options.feasibility_tolerance > 0.0, "solver.feasibility_tolerance",
          "must be > 0 (got " + FormatValue(options.feasibility_tolerance) + ")");
  RequireFinite(options.gap_tolerance, "solver.gap_tolerance");
  Require(options.gap_tolerance > 0.0, "solver.gap_tolerance",
          "must be > 0 (got " + FormatValue(options.gap_tolerance) + ")");
  Require(options.max_iterations > 0, "solver.max_iterations",
          "must be > 0 (got " + std::to_string(options.max_iterations) + ")");
}

}  // namespace foid
