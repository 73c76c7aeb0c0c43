#include "core/sdp/dsdp_solver.h"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <dsdp/dsdp5.h>

#include "core/invalid_argument.h"

namespace foid {
namespace {

struct DsdpDeleter {
  void operator()(DSDP dsdp) const { DSDPDestroy(dsdp); }
};
using DsdpHandle = std::unique_ptr<std::remove_pointer_t<DSDP>, DsdpDeleter>;

// One sparse data matrix in DSDP's packed lower-triangular layout.
struct PackedMatrix {
  std::vector<int> indices;
  std::vector<double> values;
};

// The problem in DSDP's layouts. DSDP keeps pointers into these arrays (it does not copy
// them), so an instance must outlive the DSDP handle.
struct DsdpData {
  std::vector<int> cone_block;  // problem block → SDP-cone block, or −1 for a diagonal block
  std::vector<int> lp_offset;   // problem block → first LP-cone row, or −1 for a dense block
  std::vector<int> cone_block_sizes;
  int lp_size = 0;
  // matrices[cone block][variable]: variable 0 is C, variable i + 1 is A_i.
  std::vector<std::vector<PackedMatrix>> matrices;
  // The LP cone's [c, A_1 … A_m] in column-compressed form (column v is variable v).
  std::vector<int> lp_column_starts;
  std::vector<int> lp_rows;
  std::vector<double> lp_values;
};

DsdpData Translate(const SemidefiniteProgram& problem) {
  DsdpData data;
  for (std::size_t j = 0; j < problem.block_sizes.size(); ++j) {
    if (problem.diagonal_blocks[j]) {
      data.cone_block.push_back(-1);
      data.lp_offset.push_back(data.lp_size);
      data.lp_size += problem.block_sizes[j];
    } else {
      data.cone_block.push_back(static_cast<int>(data.cone_block_sizes.size()));
      data.lp_offset.push_back(-1);
      data.cone_block_sizes.push_back(problem.block_sizes[j]);
    }
  }
  const std::size_t variables = problem.constraints.size() + 1;
  data.matrices.assign(data.cone_block_sizes.size(), std::vector<PackedMatrix>(variables));
  data.lp_column_starts.push_back(0);
  for (std::size_t v = 0; v < variables; ++v) {
    const std::vector<SdpEntry>& entries = v == 0 ? problem.objective : problem.constraints[v - 1];
    // Ordered maps sum duplicate entries and sort indices, which DSDP's sparse matrices
    // expect.
    std::vector<std::map<int, double>> packed(data.cone_block_sizes.size());
    std::map<int, double> lp_column;
    for (const SdpEntry& entry : entries) {
      const auto block = static_cast<std::size_t>(entry.block);
      if (data.cone_block[block] < 0) {
        lp_column[data.lp_offset[block] + entry.row] += entry.value;
      } else {
        // DSDP's 'P' format indexes the lower triangle row by row: (r, c), r ≥ c, is at
        // r(r+1)/2 + c. Our (row ≤ column) entry is its transpose. The value is the
        // matrix element itself; DSDP's ⟨A, X⟩ counts it twice, as ours does.
        const int r = entry.column;
        const int c = entry.row;
        packed[static_cast<std::size_t>(data.cone_block[block])][r * (r + 1) / 2 + c] +=
            entry.value;
      }
    }
    for (std::size_t k = 0; k < packed.size(); ++k) {
      for (const auto& [index, value] : packed[k]) {
        data.matrices[k][v].indices.push_back(index);
        data.matrices[k][v].values.push_back(value);
      }
    }
    for (const auto& [row, value] : lp_column) {
      data.lp_rows.push_back(row);
      data.lp_values.push_back(value);
    }
    data.lp_column_starts.push_back(static_cast<int>(data.lp_rows.size()));
  }
  return data;
}

// Every DSDP call returns 0 on success. A failure with a validated problem is a breakdown
// of the backend: it ends the solve as a numerical error naming the call.
bool Succeeded(int code, const char* call, SdpSolution& solution) {
  if (code == 0) return true;
  solution.status = SdpStatus::kNumericalError;
  solution.message = std::string("DSDP: ") + call + " returned error " + std::to_string(code);
  return false;
}

std::string ReasonName(DSDPTerminationReason reason) {
  switch (reason) {
    case DSDP_CONVERGED: return "converged";
    case DSDP_INFEASIBLE_START: return "infeasible start";
    case DSDP_SMALL_STEPS: return "small steps";
    case DSDP_INDEFINITE_SCHUR_MATRIX: return "indefinite Schur matrix";
    case DSDP_MAX_IT: return "maximum iterations";
    case DSDP_NUMERICAL_ERROR: return "numerical error";
    case DSDP_UPPERBOUND: return "dual objective reached its bound";
    case DSDP_USER_TERMINATION: return "user termination";
    case CONTINUE_ITERATING: return "still iterating";
  }
  return "reason " + std::to_string(static_cast<int>(reason));
}

std::string TypeName(DSDPSolutionType type) {
  switch (type) {
    case DSDP_PDUNKNOWN: return "feasibility unknown";
    case DSDP_PDFEASIBLE: return "primal and dual feasible";
    case DSDP_UNBOUNDED: return "dual unbounded, primal infeasible";
    case DSDP_INFEASIBLE: return "dual infeasible, primal unbounded";
  }
  return "type " + std::to_string(static_cast<int>(type));
}

// DSDP's (D) is our dual, so its "unbounded" is our primal infeasibility and its
// "infeasible" our dual infeasibility. A certificate takes precedence over the stop
// reason: DSDP often stops on small steps or the dual bound once it has one.
SdpStatus MapStatus(DSDPTerminationReason reason, DSDPSolutionType type) {
  if (type == DSDP_UNBOUNDED) return SdpStatus::kPrimalInfeasible;
  if (type == DSDP_INFEASIBLE) return SdpStatus::kDualInfeasible;
  switch (reason) {
    case DSDP_CONVERGED:
      return type == DSDP_PDFEASIBLE ? SdpStatus::kOptimal : SdpStatus::kInaccurate;
    case DSDP_MAX_IT: return SdpStatus::kMaxIterations;
    // Short steps near the optimum leave a usable, if less accurate, point.
    case DSDP_SMALL_STEPS:
      return type == DSDP_PDFEASIBLE ? SdpStatus::kInaccurate : SdpStatus::kNumericalError;
    default: return SdpStatus::kNumericalError;
  }
}

// Unpacks DSDP's row-wise lower-triangular X into a dense symmetric block.
Eigen::MatrixXd UnpackSymmetric(const double* packed, int size) {
  Eigen::MatrixXd block(size, size);
  for (int r = 0; r < size; ++r) {
    for (int c = 0; c <= r; ++c) {
      block(r, c) = packed[r * (r + 1) / 2 + c];
      block(c, r) = block(r, c);
    }
  }
  return block;
}

// Reads X and y after a solve. Returns false (and sets the solution to a numerical error)
// when DSDP cannot give them.
bool ReadPoint(const SemidefiniteProgram& problem, const DsdpData& data, DSDP dsdp,
               SDPCone sdp_cone, LPCone lp_cone, SdpSolution& solution) {
  const int m = static_cast<int>(problem.constraints.size());
  Eigen::VectorXd y(m);
  if (!Succeeded(DSDPGetY(dsdp, y.data(), m), "DSDPGetY", solution)) return false;
  if (!Succeeded(DSDPComputeX(dsdp), "DSDPComputeX", solution)) return false;
  double* lp_x = nullptr;
  int lp_size = 0;
  if (lp_cone != nullptr &&
      !Succeeded(LPConeGetXArray(lp_cone, &lp_x, &lp_size), "LPConeGetXArray", solution)) {
    return false;
  }
  if (lp_size != data.lp_size) return Succeeded(-1, "LPConeGetXArray (length)", solution);
  std::vector<Eigen::MatrixXd> x;
  for (std::size_t j = 0; j < problem.block_sizes.size(); ++j) {
    const int size = problem.block_sizes[j];
    if (data.cone_block[j] < 0) {
      x.emplace_back(Eigen::Map<const Eigen::VectorXd>(lp_x + data.lp_offset[j], size));
      continue;
    }
    double* packed = nullptr;
    int packed_size = 0;
    if (!Succeeded(SDPConeGetXArray(sdp_cone, data.cone_block[j], &packed, &packed_size),
                   "SDPConeGetXArray", solution)) {
      return false;
    }
    if (packed_size != size * (size + 1) / 2) {
      return Succeeded(-1, "SDPConeGetXArray (length)", solution);
    }
    x.push_back(UnpackSymmetric(packed, size));
  }
  solution.x = std::move(x);
  solution.y = std::move(y);
  return true;
}

class DsdpSolver final : public SdpSolver {
 public:
  explicit DsdpSolver(const SdpSolverOptions& options) : options_(options) {}
  std::string name() const override { return "dsdp"; }

 private:
  SdpSolution DoSolve(const SemidefiniteProgram& problem) const override;

  SdpSolverOptions options_;
};

// Hands the translated data to DSDP: dual objective b, one SDP cone for the dense blocks,
// one LP cone for the diagonal ones. Returns false (a numerical error in `solution`) if a
// call fails.
bool SetData(const SemidefiniteProgram& problem, const DsdpData& data, DSDP raw,
             SDPCone& sdp_cone, LPCone& lp_cone, SdpSolution& solution) {
  const int m = static_cast<int>(problem.constraints.size());
  for (int i = 0; i < m; ++i) {
    if (!Succeeded(DSDPSetDualObjective(raw, i + 1, problem.rhs[static_cast<std::size_t>(i)]),
                   "DSDPSetDualObjective", solution)) {
      return false;
    }
  }
  const int cone_blocks = static_cast<int>(data.cone_block_sizes.size());
  if (cone_blocks > 0 &&
      !Succeeded(DSDPCreateSDPCone(raw, cone_blocks, &sdp_cone), "DSDPCreateSDPCone", solution)) {
    return false;
  }
  for (int k = 0; k < cone_blocks; ++k) {
    const int size = data.cone_block_sizes[static_cast<std::size_t>(k)];
    if (!Succeeded(SDPConeSetBlockSize(sdp_cone, k, size), "SDPConeSetBlockSize", solution)) {
      return false;
    }
    for (int v = 0; v <= m; ++v) {
      const PackedMatrix& matrix =
          data.matrices[static_cast<std::size_t>(k)][static_cast<std::size_t>(v)];
      if (matrix.indices.empty()) continue;  // DSDP's default data matrix is zero
      if (!Succeeded(SDPConeSetASparseVecMat(sdp_cone, k, v, size, 1.0, 0, matrix.indices.data(),
                                             matrix.values.data(),
                                             static_cast<int>(matrix.indices.size())),
                     "SDPConeSetASparseVecMat", solution)) {
        return false;
      }
    }
  }
  if (data.lp_size == 0) return true;
  return Succeeded(DSDPCreateLPCone(raw, &lp_cone), "DSDPCreateLPCone", solution) &&
         Succeeded(LPConeSetData(lp_cone, data.lp_size, data.lp_column_starts.data(),
                                 data.lp_rows.data(), data.lp_values.data()),
                   "LPConeSetData", solution);
}

// ‖C‖_F over the stored upper triangle (an off-diagonal entry stands for two).
double ObjectiveNorm(const SemidefiniteProgram& problem) {
  double sum = 0.0;
  for (const SdpEntry& entry : problem.objective) {
    sum += (entry.row == entry.column ? 1.0 : 2.0) * entry.value * entry.value;
  }
  return std::sqrt(sum);
}

bool SetOptions(const SemidefiniteProgram& problem, const SdpSolverOptions& options, DSDP raw,
                SdpSolution& solution) {
  if (!Succeeded(DSDPSetGapTolerance(raw, options.gap_tolerance), "DSDPSetGapTolerance",
                 solution) ||
      !Succeeded(DSDPSetMaxIts(raw, options.max_iterations), "DSDPSetMaxIts", solution) ||
      !Succeeded(DSDPSetStandardMonitor(raw, 0), "DSDPSetStandardMonitor", solution)) {
    return false;
  }
  if (options.initial_point_scale == 1.0) return true;
  // Another start: y = 0 with r0 = scale·(1 + ‖C‖_F) ≥ ‖C‖₂, so that S = C + r0 I ≻ 0
  // whenever scale ≥ 1 (DSDP's own choice is the first power of 100 that makes S ≻ 0).
  return Succeeded(DSDPSetR0(raw, options.initial_point_scale * (1.0 + ObjectiveNorm(problem))),
                   "DSDPSetR0", solution);
}

SdpSolution DsdpSolver::DoSolve(const SemidefiniteProgram& problem) const {
  SdpSolution solution;
  // Declared before the handle so that it is destroyed after it (DSDP holds pointers).
  const DsdpData data = Translate(problem);
  DSDP raw = nullptr;
  if (!Succeeded(DSDPCreate(static_cast<int>(problem.constraints.size()), &raw), "DSDPCreate",
                 solution)) {
    return solution;
  }
  const DsdpHandle dsdp(raw);
  SDPCone sdp_cone = nullptr;  // both cones are owned by the DSDP handle
  LPCone lp_cone = nullptr;
  if (!SetData(problem, data, raw, sdp_cone, lp_cone, solution) ||
      !SetOptions(problem, options_, raw, solution)) {
    return solution;
  }
  // The one clock in core/: solve time is a diagnostic the report must carry, and it never
  // feeds back into the numerics.
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  DSDPTerminationReason reason = CONTINUE_ITERATING;
  if (!Succeeded(DSDPSetup(raw), "DSDPSetup", solution) ||
      !Succeeded(DSDPSolve(raw), "DSDPSolve", solution) ||
      !Succeeded(DSDPStopReason(raw, &reason), "DSDPStopReason", solution) ||
      !Succeeded(DSDPGetIts(raw, &solution.iterations), "DSDPGetIts", solution)) {
    solution.seconds = elapsed();
    return solution;
  }
  // DSDPComputeX is also where DSDP classifies the solution (it inspects the primal
  // infeasibility and the penalty r), so the type is read only after it.
  const bool have_point = ReadPoint(problem, data, raw, sdp_cone, lp_cone, solution);
  DSDPSolutionType type = DSDP_PDUNKNOWN;
  const bool have_type =
      have_point && Succeeded(DSDPGetSolutionType(raw, &type), "DSDPGetSolutionType", solution);
  solution.seconds = elapsed();
  if (!have_type) {
    solution.message += " after DSDP stopped with: " + ReasonName(reason);
    return solution;
  }
  solution.status = MapStatus(reason, type);
  solution.message = "DSDP: " + ReasonName(reason) + ", " + TypeName(type);
  return solution;
}

}  // namespace

std::unique_ptr<SdpSolver> MakeDsdpSolver(const SdpSolverOptions& options) {
  ValidateSdpSolverOptions(options);
  return std::make_unique<DsdpSolver>(options);
}

}  // namespace foid
