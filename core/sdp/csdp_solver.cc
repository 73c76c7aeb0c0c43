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
#include "core/sdp/coupling_reduction.h"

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

// A reduced program must promise at most this share of the given one's Schur work.
constexpr double kRequiredSchurSaving = 0.75;

// The flops of one Schur complement by CSDP's op_o, as its own cost model has them: a
// constraint block it handles as dense costs two products with the block (4 n³); sparse
// blocks cost the product of their entry counts, pair by pair (Σ nnz)². Entry counts are
// taken before merging, an upper bound.
double EstimatedSchurWork(const SemidefiniteProgram& problem) {
  const int k = static_cast<int>(problem.constraints.size());
  const std::size_t blocks = problem.block_sizes.size();
  std::vector<double> dense_work(blocks, 0.0);
  std::vector<double> sparse_entries(blocks, 0.0);
  std::vector<int> count(blocks, 0);
  for (const std::vector<SdpEntry>& constraint : problem.constraints) {
    std::fill(count.begin(), count.end(), 0);
    for (const SdpEntry& entry : constraint) ++count[static_cast<std::size_t>(entry.block)];
    for (std::size_t b = 0; b < blocks; ++b) {
      if (count[b] == 0) continue;
      const double size = problem.block_sizes[b];
      if (IsSparse(k, count[b], problem.block_sizes[b], problem.diagonal_blocks[b]) != 0) {
        sparse_entries[b] += count[b];
      } else {
        dense_work[b] += 4.0 * size * size * size;
      }
    }
  }
  double work = 0.0;
  for (std::size_t b = 0; b < blocks; ++b) {
    work += dense_work[b] + sparse_entries[b] * sparse_entries[b];
  }
  return work;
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

// CSDP's documented defaults (its user's guide, param.csdp), with our tolerances and cap.
paramstruc Parameters(const SdpSolverOptions& options) {
  paramstruc parameters{};
  parameters.axtol = options.feasibility_tolerance;
  parameters.atytol = options.feasibility_tolerance;
  parameters.objtol = options.gap_tolerance;
  parameters.pinftol = 1e8;
  parameters.dinftol = 1e8;
  parameters.maxiter = options.max_iterations;
  parameters.minstepfrac = 0.90;
  parameters.maxstepfrac = 0.97;
  parameters.minstepp = 1e-8;
  parameters.minstepd = 1e-8;
  parameters.usexzgap = 1;
  parameters.tweakgap = 0;
  parameters.affine = 0;
  parameters.perturbobj = 1;
  parameters.fastmode = 0;
  return parameters;
}

// Multiplies a CSDP block matrix in place (initsoln's X0 = αI, Z0 = βI; both diagonal or
// dense blocks).
void Scale(const blockmatrix& matrix, double factor) {
  for (int j = 1; j <= matrix.nblocks; ++j) {
    blockrec& block = matrix.blocks[j];
    const auto size = static_cast<std::size_t>(block.blocksize);
    if (block.blockcategory == DIAG) {
      for (std::size_t i = 1; i <= size; ++i) block.data.vec[i] *= factor;
    } else {
      for (std::size_t i = 0; i < size * size; ++i) block.data.mat[i] *= factor;
    }
  }
}

// CSDP's sdp() keeps its iteration count in a local variable, but it calls user_exit() at
// the top of every iteration with the current X (and once more per iteration, during its
// affine-step test, with a trial matrix). foid defines user_exit below, which the dynamic
// linker binds in place of libsdp's (it is called through the PLT), and counts the calls
// made with the solve's own X. The counter is per thread and set only for the duration of
// one sdp() call; CSDP is not thread-safe anyway (SdpSolver).
struct IterationCounter {
  const blockrec* iterate = nullptr;  // X.blocks of the solve being counted
  int iterations = 0;
};
thread_local IterationCounter* active_counter = nullptr;

class CountIterations {
 public:
  explicit CountIterations(IterationCounter& counter) : previous_(active_counter) {
    active_counter = &counter;
  }
  ~CountIterations() { active_counter = previous_; }
  CountIterations(const CountIterations&) = delete;
  CountIterations& operator=(const CountIterations&) = delete;

 private:
  IterationCounter* previous_;
};

// The workspace sdp() needs besides the problem: what easy_sdp allocates.
struct CsdpWorkspace {
  explicit CsdpWorkspace(const CsdpProblem& csdp)
      : work1(csdp.c, false), work2(csdp.c, false), work3(csdp.c, false),
        best_x(csdp.c, true), best_z(csdp.c, true), chol_x_inv(csdp.c, true),
        chol_z_inv(csdp.c, true), z_inverse(csdp.c, false), dz(csdp.c, false),
        dx(csdp.c, false),
        vector_size(static_cast<std::size_t>(std::max(csdp.n, csdp.k)) + 1),
        work_vectors(8, std::vector<double>(vector_size)), diag_o(vector_size),
        best_y(static_cast<std::size_t>(csdp.k) + 1), rhs(best_y.size()), dy(best_y.size()),
        dy1(best_y.size()), fp(best_y.size()),
        // as easy_sdp: an odd stride, for the cache
        ldam(csdp.k % 2 == 0 ? csdp.k + 1 : csdp.k),
        o(static_cast<std::size_t>(ldam) * static_cast<std::size_t>(ldam)) {}

  WorkMatrix work1, work2, work3, best_x, best_z, chol_x_inv, chol_z_inv, z_inverse, dz, dx;
  std::size_t vector_size;
  std::vector<std::vector<double>> work_vectors;
  std::vector<double> diag_o, best_y, rhs, dy, dy1, fp;
  int ldam;
  std::vector<double> o;
};

constexpr int kPrintLevel = 0;

// What easy_sdp does before sdp(), minus initparams (reads ./param.csdp, prints) and
// checkc/checkconstraints (exit() on bad input; Solve has validated already). Returns the
// constraint blocks linked by block, which sdp() takes as `byblocks`.
std::vector<sparseblock*> LinkByBlocks(const CsdpProblem& csdp) {
  std::vector<sparseblock*> by_blocks(static_cast<std::size_t>(csdp.c.nblocks) + 1, nullptr);
  std::vector<sparseblock*> last(by_blocks.size(), nullptr);
  for (int i = 1; i <= csdp.k; ++i) {
    for (sparseblock* p = csdp.constraints[i].blocks; p != nullptr; p = p->next) {
      const auto block = static_cast<std::size_t>(p->blocknum);
      p->nextbyblock = nullptr;
      if (last[block] != nullptr) last[block]->nextbyblock = p; else by_blocks[block] = p;
      last[block] = p;
    }
  }
  return by_blocks;
}

// Runs sdp() from initsoln's start (scaled), and returns its code and iteration count.
int RunSdp(CsdpProblem& csdp, const SdpSolverOptions& options, int& iterations) {
  std::vector<sparseblock*> by_blocks = LinkByBlocks(csdp);
  CsdpWorkspace w(csdp);
  Fill fill;
  makefill(csdp.k, csdp.c, csdp.constraints, &fill.structure, w.work1.get(), kPrintLevel);
  sort_entries(csdp.k, csdp.c, csdp.constraints);
  initsoln(csdp.n, csdp.k, csdp.c, csdp.a, csdp.constraints, &csdp.x, &csdp.y, &csdp.z);
  if (options.initial_point_scale != 1.0) {
    Scale(csdp.x, options.initial_point_scale);
    Scale(csdp.z, options.initial_point_scale);
  }
  IterationCounter counter{csdp.x.blocks, 0};
  const CountIterations scope(counter);
  double primal_objective = 0.0;
  double dual_objective = 0.0;
  std::vector<std::vector<double>>& v = w.work_vectors;
  const int code = sdp(csdp.n, csdp.k, csdp.c, csdp.a, 0.0, csdp.constraints, by_blocks.data(),
                       fill.structure, csdp.x, csdp.y, csdp.z, w.chol_x_inv.get(),
                       w.chol_z_inv.get(), &primal_objective, &dual_objective, w.work1.get(),
                       w.work2.get(), w.work3.get(), v[0].data(), v[1].data(), v[2].data(),
                       v[3].data(), v[4].data(), v[5].data(), v[6].data(), v[7].data(),
                       w.diag_o.data(), w.best_x.get(), w.best_y.data(), w.best_z.get(),
                       w.z_inverse.get(), w.o.data(), w.rhs.data(), w.dz.get(), w.dx.get(),
                       w.dy.data(), w.dy1.data(), w.fp.data(), kPrintLevel,
                       Parameters(options));
  iterations = counter.iterations;
  return code;
}

// X (CSDP's own) and y = −y' of the returned point.
void ReadPoint(const CsdpProblem& csdp, SdpSolution& solution) {
  for (int j = 1; j <= csdp.x.nblocks; ++j) {
    const blockrec& block = csdp.x.blocks[j];
    const int size = block.blocksize;
    if (block.blockcategory == DIAG) {
      solution.x.emplace_back(Eigen::Map<const Eigen::VectorXd>(block.data.vec + 1, size));
    } else {  // column-major with leading dimension `size`, exactly Eigen's default
      solution.x.emplace_back(Eigen::Map<const Eigen::MatrixXd>(block.data.mat, size, size));
    }
  }
  solution.y = -Eigen::Map<const Eigen::VectorXd>(csdp.y + 1, csdp.k);  // y = −y'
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
  // Scenario constraints beyond the Gram block's rank cost a Schur product each and add
  // nothing (coupling_reduction.h); CSDP solves the equivalent program with fewer, when its
  // cost model says that saves at least a quarter: the rotation mixes the small blocks'
  // entries of every rotated constraint, which on a small Gram block costs more than it
  // saves, and one row fewer of four (the nominal designs, whose b0 and b1 gradients are
  // shifts of one another) saved nothing measurable and cost E two iterations at m = 160
  // (bench/results.md, Design SDP).
  CouplingReduction reduction = options_.reduce_block_coupling
                                    ? ReduceBlockCoupling(problem)
                                    : CouplingReduction{problem, {}, {}, -1, 0, 0};
  if (reduction.rotation.size() != 0 &&
      EstimatedSchurWork(reduction.program) > kRequiredSchurSaving * EstimatedSchurWork(problem)) {
    reduction = CouplingReduction{problem, {}, {}, -1, 0, 0};
  }
  CsdpProblem csdp;
  BuildProblem(reduction.program, csdp);
  SdpSolution solution;
  const int code = RunSdp(csdp, options_, solution.iterations);
  solution.status = MapReturnCode(code);
  solution.message = "CSDP: " + std::string(ReturnCodeName(code)) + " (return code " +
                     std::to_string(code) + ")";
  ReadPoint(csdp, solution);
  solution.y = reduction.OriginalDual(solution.y);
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

// CSDP's per-iteration hook (declared in csdp/declarations.h), defined here to count
// iterations (see IterationCounter). Returning 0 lets CSDP continue, as its default does.
extern "C" int user_exit(int /*n*/, int /*k*/, struct blockmatrix /*C*/, double* /*a*/,
                         double /*dobj*/, double /*pobj*/, double /*constant_offset*/,
                         struct constraintmatrix* /*constraints*/, struct blockmatrix X,
                         double* /*y*/, struct blockmatrix /*Z*/,
                         struct paramstruc /*params*/) {
  foid::IterationCounter* counter = foid::active_counter;
  if (counter != nullptr && X.blocks == counter->iterate) ++counter->iterations;
  return 0;
}
