#include "core/sdp/csdp_solver.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdlib>
#include <map>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include <csdp/declarations.h>

#include "core/invalid_argument.h"

namespace foid {
namespace {

// CSDP frees what it is given with free(), so everything it owns comes from calloc.
template <typename T>
T* Allocate(std::size_t count) {
  void* memory = std::calloc(count, sizeof(T));
  if (memory == nullptr) throw std::bad_alloc();
  return static_cast<T*>(memory);
}

// The problem and the iterate in CSDP's layout: 1-based blocks, vectors and constraints;
// dense blocks column-major. One owner, released with CSDP's own free_prob. BuildProblem
// keeps every field consistent at each step, so a throw part-way leaks nothing.
struct CsdpProblem {
  CsdpProblem() = default;
  ~CsdpProblem() { free_prob(n, k, c, a, constraints, x, y, z); }
  CsdpProblem(const CsdpProblem&) = delete;
  CsdpProblem& operator=(const CsdpProblem&) = delete;

  int n = 0;  // total dimension, Σ block sizes
  int k = 0;  // number of constraints
  blockmatrix c{};
  double* a = nullptr;
  constraintmatrix* constraints = nullptr;
  blockmatrix x{};  // x, y, z are allocated by initsoln
  double* y = nullptr;
  blockmatrix z{};
};

// easy_sdp's hand-tuned rule for handling a constraint block as sparse.
int IsSparse(int constraints, int entries, int block_size, bool diagonal) {
  const double k = constraints;
  const double nnz = entries;
  const double size = block_size;
  const bool dense = k * k * nnz * nnz > 0.125 * k * size * size * size && entries > 5;
  return diagonal || !dense ? 1 : 0;
}

void BuildProblem(const SemidefiniteProgram& problem, CsdpProblem& csdp) {
  const int blocks = static_cast<int>(problem.block_sizes.size());
  csdp.c.blocks = Allocate<blockrec>(static_cast<std::size_t>(blocks) + 1);
  csdp.c.nblocks = blocks;
  for (int j = 1; j <= blocks; ++j) {
    blockrec& block = csdp.c.blocks[j];
    block.blocksize = problem.block_sizes[static_cast<std::size_t>(j - 1)];
    csdp.n += block.blocksize;
    const auto size = static_cast<std::size_t>(block.blocksize);
    if (problem.diagonal_blocks[static_cast<std::size_t>(j - 1)]) {
      block.blockcategory = DIAG;
      block.data.vec = Allocate<double>(size + 1);
    } else {
      block.blockcategory = MATRIX;
      block.data.mat = Allocate<double>(size * size);
    }
  }
  // C' = −C, so that CSDP's maximization is our minimization.
  for (const SdpEntry& entry : problem.objective) {
    blockrec& block = csdp.c.blocks[entry.block + 1];
    if (block.blockcategory == DIAG) {
      block.data.vec[entry.row + 1] -= entry.value;
      continue;
    }
    const int size = block.blocksize;
    block.data.mat[entry.column * size + entry.row] -= entry.value;
    if (entry.row != entry.column) block.data.mat[entry.row * size + entry.column] -= entry.value;
  }
  const int k = static_cast<int>(problem.constraints.size());
  csdp.a = Allocate<double>(static_cast<std::size_t>(k) + 1);
  csdp.constraints = Allocate<constraintmatrix>(static_cast<std::size_t>(k) + 1);
  csdp.k = k;
  for (int i = 1; i <= k; ++i) {
    csdp.a[i] = problem.rhs[static_cast<std::size_t>(i - 1)];
    // CSDP rejects duplicate entries (exit(206) in its checks) and wants one sparse block
    // per matrix block, so merge first: (block, row, column) → summed value, ordered.
    std::map<std::pair<int, std::pair<int, int>>, double> merged;
    for (const SdpEntry& entry : problem.constraints[static_cast<std::size_t>(i - 1)]) {
      merged[{entry.block + 1, {entry.row + 1, entry.column + 1}}] += entry.value;
    }
    sparseblock** tail = &csdp.constraints[i].blocks;
    for (auto it = merged.begin(); it != merged.end();) {
      const int block = it->first.first;
      int count = 0;
      for (auto end = it; end != merged.end() && end->first.first == block; ++end) ++count;
      auto* sparse = Allocate<sparseblock>(1);
      *tail = sparse;  // linked at once, so that free_prob releases it on a throw
      tail = &sparse->next;
      sparse->blocknum = block;
      sparse->blocksize = csdp.c.blocks[block].blocksize;
      sparse->constraintnum = i;
      sparse->entries = Allocate<double>(static_cast<std::size_t>(count) + 1);
      sparse->iindices = Allocate<int>(static_cast<std::size_t>(count) + 1);
      sparse->jindices = Allocate<int>(static_cast<std::size_t>(count) + 1);
      sparse->numentries = count;
      for (int e = 1; e <= count; ++e, ++it) {
        sparse->iindices[e] = it->first.second.first;
        sparse->jindices[e] = it->first.second.second;
        sparse->entries[e] = it->second;
      }
      sparse->issparse =
          IsSparse(k, count, sparse->blocksize, csdp.c.blocks[block].blockcategory == DIAG);
    }
  }
}

// A CSDP block matrix owned here (CSDP's work storage).
class WorkMatrix {
 public:
  WorkMatrix(const blockmatrix& shape, bool packed) : packed_(packed) {
    if (packed) alloc_mat_packed(shape, &matrix_); else alloc_mat(shape, &matrix_);
  }
  ~WorkMatrix() {
    if (packed_) free_mat_packed(matrix_); else free_mat(matrix_);
  }
  WorkMatrix(const WorkMatrix&) = delete;
  WorkMatrix& operator=(const WorkMatrix&) = delete;
  const blockmatrix& get() const { return matrix_; }

 private:
  blockmatrix matrix_{};
  bool packed_;
};

// CSDP's "fill" structure, built by makefill; freed the way easy_sdp frees it.
struct Fill {
  constraintmatrix structure{};
  ~Fill() {
    sparseblock* block = structure.blocks;
    while (block != nullptr) {
      sparseblock* next = block->next;
      std::free(block->entries);
      std::free(block->iindices);
      std::free(block->jindices);
      std::free(block);
      block = next;
    }
  }
};

SdpStatus MapReturnCode(int code) {
  switch (code) {
    case 0: return SdpStatus::kOptimal;
    case 1: return SdpStatus::kPrimalInfeasible;
    case 2: return SdpStatus::kDualInfeasible;
    case 3: return SdpStatus::kInaccurate;
    case 4: return SdpStatus::kMaxIterations;
    default: return SdpStatus::kNumericalError;  // 5-10: stuck, no progress, singular, NaN
  }
}

const char* ReturnCodeName(int code) {
  switch (code) {
    case 0: return "solved";
    case 1: return "primal infeasible (certificate found)";
    case 2: return "dual infeasible (certificate found)";
    case 3: return "solved to reduced accuracy";
    case 4: return "maximum iterations reached";
    case 5: return "stuck at the edge of primal feasibility";
    case 6: return "stuck at the edge of dual feasibility";
    case 7: return "lack of progress";
    case 8: return "X, Z or O was singular";
    case 9: return "NaN or Inf detected";
    case 10: return "stopped by a signal";
    default: return "unknown return code";
  }
}

class CsdpSolver final : public SdpSolver {
 public:
  explicit CsdpSolver(const SdpSolverOptions& options) : options_(options) {}
  std::string name() const override { return "csdp"; }

 private:
  SdpSolution DoSolve(const SemidefiniteProgram& problem) const override;

  SdpSolverOptions options_;
};

SdpSolution CsdpSolver::DoSolve(const SemidefiniteProgram& problem) const {
  // The one clock in core/: solve time is a diagnostic the report must carry, and it never
  // feeds back into the numerics. Setup is included; it is part of the backend's cost.
  const auto start = std::chrono::steady_clock::now();
  CsdpProblem csdp;
  BuildProblem(problem, csdp);
  const int n = csdp.n;
  const int k = csdp.k;
  const blockmatrix& c = csdp.c;

  // What easy_sdp does before sdp(), minus initparams (reads ./param.csdp, prints) and
  // checkc/checkconstraints (exit() on bad input; Solve has validated already).
  std::vector<sparseblock*> by_blocks(static_cast<std::size_t>(c.nblocks) + 1, nullptr);
  std::vector<sparseblock*> last(static_cast<std::size_t>(c.nblocks) + 1, nullptr);
  for (int i = 1; i <= k; ++i) {
    for (sparseblock* p = csdp.constraints[i].blocks; p != nullptr; p = p->next) {
      const auto block = static_cast<std::size_t>(p->blocknum);
      p->nextbyblock = nullptr;
      if (last[block] != nullptr) last[block]->nextbyblock = p; else by_blocks[block] = p;
      last[block] = p;
    }
  }
  const WorkMatrix work1(c, false), work2(c, false), work3(c, false);
  const WorkMatrix best_x(c, true), best_z(c, true), chol_x_inv(c, true), chol_z_inv(c, true);
  const WorkMatrix z_inverse(c, false), dz(c, false), dx(c, false);
  constexpr int kPrintLevel = 0;
  Fill fill;
  makefill(k, c, csdp.constraints, &fill.structure, work1.get(), kPrintLevel);
  sort_entries(k, c, csdp.constraints);
  initsoln(n, k, c, csdp.a, csdp.constraints, &csdp.x, &csdp.y, &csdp.z);

  const auto vector_size = static_cast<std::size_t>(std::max(n, k)) + 1;
  std::vector<std::vector<double>> work_vectors(8, std::vector<double>(vector_size));
  std::vector<double> diag_o(vector_size), best_y(static_cast<std::size_t>(k) + 1);
  std::vector<double> rhs(best_y.size()), dy(best_y.size()), dy1(best_y.size()),
      fp(best_y.size());
  const int ldam = k % 2 == 0 ? k + 1 : k;  // as easy_sdp: an odd stride, for the cache
  std::vector<double> o(static_cast<std::size_t>(ldam) * static_cast<std::size_t>(ldam));

  // CSDP's documented defaults (its user's guide, param.csdp), with our tolerance and cap.
  paramstruc parameters{};
  parameters.axtol = 1e-8;
  parameters.atytol = 1e-8;
  parameters.objtol = options_.gap_tolerance;
  parameters.pinftol = 1e8;
  parameters.dinftol = 1e8;
  parameters.maxiter = options_.max_iterations;
  parameters.minstepfrac = 0.90;
  parameters.maxstepfrac = 0.97;
  parameters.minstepp = 1e-8;
  parameters.minstepd = 1e-8;
  parameters.usexzgap = 1;
  parameters.tweakgap = 0;
  parameters.affine = 0;
  parameters.perturbobj = 1;
  parameters.fastmode = 0;

  double primal_objective = 0.0;
  double dual_objective = 0.0;
  const int code =
      sdp(n, k, c, csdp.a, 0.0, csdp.constraints, by_blocks.data(), fill.structure, csdp.x,
          csdp.y, csdp.z, chol_x_inv.get(), chol_z_inv.get(), &primal_objective,
          &dual_objective, work1.get(), work2.get(), work3.get(), work_vectors[0].data(),
          work_vectors[1].data(), work_vectors[2].data(), work_vectors[3].data(),
          work_vectors[4].data(), work_vectors[5].data(), work_vectors[6].data(),
          work_vectors[7].data(), diag_o.data(), best_x.get(), best_y.data(), best_z.get(),
          z_inverse.get(), o.data(), rhs.data(), dz.get(), dx.get(), dy.data(), dy1.data(),
          fp.data(), kPrintLevel, parameters);

  SdpSolution solution;
  solution.status = MapReturnCode(code);
  solution.message = "CSDP: " + std::string(ReturnCodeName(code)) + " (return code " +
                     std::to_string(code) + ")";
  solution.iterations = 0;  // sdp() keeps its iteration count to itself
  for (int j = 1; j <= csdp.x.nblocks; ++j) {
    const blockrec& block = csdp.x.blocks[j];
    const int size = block.blocksize;
    if (block.blockcategory == DIAG) {
      solution.x.emplace_back(Eigen::Map<const Eigen::VectorXd>(block.data.vec + 1, size));
    } else {  // column-major with leading dimension `size`, exactly Eigen's default
      solution.x.emplace_back(Eigen::Map<const Eigen::MatrixXd>(block.data.mat, size, size));
    }
  }
  solution.y = -Eigen::Map<const Eigen::VectorXd>(csdp.y + 1, k);  // y = −y'
  solution.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

}  // namespace

std::unique_ptr<SdpSolver> MakeCsdpSolver(const SdpSolverOptions& options) {
  ValidateSdpSolverOptions(options);
  return std::make_unique<CsdpSolver>(options);
}

}  // namespace foid
