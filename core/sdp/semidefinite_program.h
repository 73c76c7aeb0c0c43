#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace foid {

/// One entry of a block-diagonal symmetric matrix. Only the upper triangle is stored
/// (row <= column); an off-diagonal entry stands for both (row, column) and (column, row),
/// so it counts twice in the inner product ⟨A, X⟩ = Σ_ij A_ij X_ij. Indices are 0-based.
/// Repeated (block, row, column) entries of one matrix add up.
struct SdpEntry {
  int block = 0;
  int row = 0;
  int column = 0;
  double value = 0.0;
};

/// A semidefinite program in the primal-dual standard form shared by DSDP and CSDP:
///
///   primal:  minimize ⟨C, X⟩   subject to ⟨A_i, X⟩ = b_i (i = 1..m),   X ⪰ 0
///   dual:    maximize bᵀy      subject to S = C − Σ_i y_i A_i ⪰ 0
///
/// X, S, C and every A_i are block diagonal with the blocks in `block_sizes`; a block
/// flagged in `diagonal_blocks` is a vector of non-negative scalars (an LP cone) and only
/// its diagonal entries may be used. Plain struct: the formulation builds it, a backend
/// solves it.
struct SemidefiniteProgram {
  std::vector<int> block_sizes;
  std::vector<bool> diagonal_blocks;  ///< Same length as block_sizes.
  std::vector<SdpEntry> objective;    ///< C
  std::vector<std::vector<SdpEntry>> constraints;  ///< A_1 … A_m
  std::vector<double> rhs;                         ///< b_1 … b_m

  int AddBlock(int size, bool diagonal = false);  ///< Returns the new block's index.
  /// Adds a constraint ⟨A, X⟩ = b and returns its index.
  int AddConstraint(std::vector<SdpEntry> entries, double rhs_value);
};

/// How a solve ended, separate from whether the call itself failed (OSQP's convention).
enum class SdpStatus {
  kOptimal = 0,            ///< Converged to the requested accuracy.
  kInaccurate = 1,         ///< Stopped with a usable but less accurate point.
  kPrimalInfeasible = 2,   ///< No X satisfies the constraints (dual unbounded).
  kDualInfeasible = 3,     ///< The dual has no feasible point (primal unbounded).
  kMaxIterations = 4,
  kNumericalError = 5,     ///< The backend broke down; no usable point.
};
const char* ToString(SdpStatus status);

/// The outcome of SdpSolver::Solve. x and y are the backend's last point; s,
/// primal_objective, dual_objective and primal_residual are recomputed from them by Solve
/// (s = C − Σ y_i A_i, ⟨C, X⟩, bᵀy, max_i |⟨A_i, X⟩ − b_i| / (1 + |b_i|)), so that every
/// backend reports the numbers of the point it returns.
/// They are empty/zero when the backend gave no point. On kPrimalInfeasible, y is the
/// backend's evidence (CSDP: a Farkas certificate; DSDP: its last, bound-limited iterate).
struct SdpSolution {
  SdpStatus status = SdpStatus::kNumericalError;
  std::vector<Eigen::MatrixXd> x;  ///< Primal blocks (diagonal blocks as n×1 columns).
  std::vector<Eigen::MatrixXd> s;  ///< Dual slack blocks, same layout.
  Eigen::VectorXd y;               ///< Dual variables, one per constraint.
  double primal_objective = 0.0;   ///< ⟨C, X⟩
  double dual_objective = 0.0;     ///< bᵀy
  double primal_residual = 0.0;    ///< max_i |⟨A_i, X⟩ − b_i| / (1 + |b_i|); 0 without a point
  int iterations = 0;
  double seconds = 0.0;            ///< Wall time of the backend's solve (a diagnostic).
  std::string message;             ///< The backend's own stop reason, for the report.
};

struct SdpSolverOptions {
  double gap_tolerance = 1e-9;   ///< Relative duality gap at which to stop.
  /// Relative primal and dual infeasibility at which CSDP stops (its axtol and atytol; its
  /// documented default 1e-8). DSDP ignores it: it keeps its dual iterate feasible.
  double feasibility_tolerance = 1e-8;
  int max_iterations = 500;
  /// Another starting point for a retry: > 1 starts the interior-point method further
  /// inside the cone. CSDP multiplies its initial X and Z (initsoln's αI, βI) by it; DSDP
  /// multiplies the initial infeasibility variable r0 it would choose by it. 1 = the
  /// backend's own start.
  double initial_point_scale = 1.0;
  /// CSDP: solve the equivalent program in which only as many constraints touch the largest
  /// dense block as its constraint entries have rank (coupling_reduction.h). The point and the
  /// optimum are those of the program given; DSDP ignores it.
  bool reduce_block_coupling = true;
};

/// Throws InvalidArgument ("solver.gap_tolerance", "solver.feasibility_tolerance",
/// "solver.max_iterations", "solver.initial_point_scale") unless the tolerances and the
/// scale are finite and positive and the iteration limit positive.
void ValidateSdpSolverOptions(const SdpSolverOptions& options);

/// A backend. The public entry validates the problem (structure only: indices in range,
/// matching sizes, finite values; a programming error aborts) and never throws for a
/// numerical outcome: infeasibility or breakdown come back in SdpSolution::status.
/// It does not trust a backend's claim of optimality: a kOptimal point whose recomputed
/// relative gap |p − d| / (1 + |p| + |d|) or relative primal residual
/// max_i |⟨A_i, X⟩ − b_i| / (1 + |b_i|) exceeds 1e-5 is reported as kInaccurate.
/// Backends are NOT thread-safe (DSDP and CSDP keep global state); the daemon isolates
/// them in worker processes.
/// Checks a claim of primal infeasibility independently of the backend (Farkas' lemma):
/// for any y, every X ⪰ 0 with ⟨A_i, X⟩ = b_i satisfies bᵀy = ⟨Σ y_i A_i, X⟩ ≤
/// λ⁺_max(Σ y_i A_i) · tr X. So a y with bᵀy > 0 proves that no feasible X has
/// tr X < bᵀy / λ⁺_max(Σ y_i A_i). Returns that trace bound: +∞ for an exact certificate
/// (Σ y_i A_i ⪯ 0), 0 when bᵀy ≤ 0 or y has the wrong length (no evidence at all).
double InfeasibilityTraceBound(const SemidefiniteProgram& problem, const Eigen::VectorXd& y);

class SdpSolver {
 public:
  virtual ~SdpSolver() = default;
  SdpSolution Solve(const SemidefiniteProgram& problem) const;
  virtual std::string name() const = 0;

 private:
  virtual SdpSolution DoSolve(const SemidefiniteProgram& problem) const = 0;
};

}  // namespace foid
