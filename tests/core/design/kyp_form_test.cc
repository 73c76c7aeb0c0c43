// The same A-optimal design with positivity by the KYP (positive-real) lemma instead of
// the Gram form: an independent formulation, in the solver's dual, that must reach the
// same optimum.
//
// Φu(ω) = H(e^{jω}) + H(e^{jω})*, H(z) = c_0/2 + Σ_{k≥1} c_k z^{−k} = D + C (zI − A)⁻¹ B with
// A the (m−1)×(m−1) down-shift, B = e_1, C = [c_1 … c_{m−1}], D = c_0/2; Φu ≥ 0 ⇔ ∃ P = Pᵀ:
//   [[P − AᵀPA, Cᵀ − AᵀPB], [C − BᵀPA, D + Dᵀ − BᵀPB]] ⪰ 0.
#include <cmath>

#include <gtest/gtest.h>

#include "core/model/continuous_model.h"
#include "core/design/input_design.h"
#include "core/sdp/csdp_solver.h"
#include "core/sdp/dsdp_solver.h"
#include "core/model/zero_order_hold.h"

namespace foid {
namespace {

// An LMI F_0 + Σ_i y_i F_i ⪰ 0 in the dual standard form S = C − Σ y_i A_i (C = F_0,
// A_i = −F_i); maximize bᵀy.
class DualLmiBuilder {
 public:
  DualLmiBuilder(int variables, SemidefiniteProgram& sdp) : sdp_(sdp) {
    sdp_.constraints.assign(variables, {});
    sdp_.rhs.assign(variables, 0.0);
  }
  // Adds coefficient·(E_rc + E_cr) (or E_rr) of variable i (−1: the constant F_0).
  void Add(int variable, int block, int row, int column, double coefficient) {
    if (row > column) std::swap(row, column);
    if (variable < 0) sdp_.objective.push_back({block, row, column, coefficient});
    else sdp_.constraints[variable].push_back({block, row, column, -coefficient});
  }
  void Maximize(int variable, double weight) { sdp_.rhs[variable] += weight; }

 private:
  SemidefiniteProgram& sdp_;
};

// Variables: c_0 … c_{m−1}, P (upper triangle), W (upper triangle).
std::vector<double> KypAOptimalSpectrum(const FisherInformationBasis& basis, double power,
                                        const SdpSolver& solver) {
  const int m = static_cast<int>(basis.terms.size());
  const int n = static_cast<int>(basis.free.size());
  const int p_size = m - 1;
  const int p_count = p_size * (p_size + 1) / 2;
  const int w_count = n * (n + 1) / 2;
  auto p_index = [&](int r, int c) {
    if (r > c) std::swap(r, c);
    return m + r * p_size - r * (r - 1) / 2 + (c - r);
  };
  auto w_index = [&](int r, int c) {
    if (r > c) std::swap(r, c);
    return m + p_count + r * n - r * (r - 1) / 2 + (c - r);
  };
  // Whitening and the δ = 1 scaling, as the Gram formulation does (Q = L⁻¹/‖L⁻¹‖).
  const Eigen::LLT<Eigen::MatrixXd> cholesky(basis.terms[0]);
  const Eigen::MatrixXd inverse_factor = cholesky.matrixL().solve(Eigen::MatrixXd::Identity(n, n));
  const Eigen::MatrixXd q = inverse_factor / inverse_factor.norm();

  SemidefiniteProgram sdp;
  const int kyp = sdp.AddBlock(m);
  const int schur = sdp.AddBlock(2 * n);
  const int budget = sdp.AddBlock(1, true);
  DualLmiBuilder lmi(m + p_count + w_count, sdp);
  // KYP block: top-left P − AᵀPA (A down-shift: (AᵀPA)_{ij} = P_{i+1,j+1}), top-right
  // column Cᵀ − AᵀPB (B = e_1: (AᵀPB)_i = P_{i+1,0}), corner c_0 − P_00.
  for (int i = 0; i < p_size; ++i) {
    for (int j = i; j < p_size; ++j) {
      lmi.Add(p_index(i, j), kyp, i, j, 1.0);
      if (i + 1 < p_size && j + 1 < p_size) lmi.Add(p_index(i + 1, j + 1), kyp, i, j, -1.0);
    }
    lmi.Add(1 + i, kyp, i, p_size, 1.0);  // C_i = c_{i+1}
    if (i + 1 < p_size) lmi.Add(p_index(i + 1, 0), kyp, i, p_size, -1.0);
  }
  lmi.Add(0, kyp, p_size, p_size, 1.0);  // D + Dᵀ = c_0
  lmi.Add(p_index(0, 0), kyp, p_size, p_size, -1.0);
  // Schur block [[W, Qᵀ], [Q, M̃(c)]].
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) lmi.Add(w_index(i, j), schur, i, j, 1.0);
    for (int j = 0; j < n; ++j) lmi.Add(-1, schur, j, n + i, q(i, j));
  }
  for (int k = 0; k < m; ++k) {
    const Eigen::MatrixXd whitened = inverse_factor * basis.terms[k] * inverse_factor.transpose();
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) lmi.Add(k, schur, n + i, n + j, whitened(i, j));
  }
  // Budget 1 − c_0 ≥ 0; maximize −tr W.
  lmi.Add(-1, budget, 0, 0, 1.0);
  lmi.Add(0, budget, 0, 0, -1.0);
  for (int i = 0; i < n; ++i) lmi.Maximize(w_index(i, i), -1.0);

  const SdpSolution solution = solver.Solve(sdp);
  // DSDP ends this form with "small steps" (inaccurate) at α = 0.9 yet within 1e-6 of the
  // optimum — one reason the design uses the Gram form, which it solves to "optimal".
  EXPECT_TRUE(solution.status == SdpStatus::kOptimal || solution.status == SdpStatus::kInaccurate)
      << solver.name() << ": " << solution.message;
  std::vector<double> c(m);
  for (int k = 0; k < m; ++k) c[k] = power * solution.y(k);
  return c;
}

TEST(KypForm, ReachesTheGramFormOptimum) {
  for (double alpha : {1.0, 0.9}) {
    const DiscreteOeModel model = OeModelFromStateSpace(DiscretizeZeroOrderHold(
        ApproximateFractionalPlant(FractionalInertialPlant(1, 1, alpha), {}).state_space, 0.05));
    const FisherInformationBasis basis = ComputeFisherInformationBasis(model, {0, 1}, 0.1, 20);
    InputDesignProblem problem;
    problem.power_bound = 170.0;
    const InputDesign gram = DesignInput(basis, problem, *MakeDsdpSolver());
    for (const auto& solver : {MakeDsdpSolver(), MakeCsdpSolver()}) {
      const std::vector<double> c = KypAOptimalSpectrum(basis, 170.0, *solver);
      const double kyp_value = FisherInformation(basis, c).inverse().trace() / 500.0;
      EXPECT_NEAR(kyp_value, gram.objective_value, 1e-6 * gram.objective_value)
          << "α = " << alpha << ", " << solver->name();
      EXPECT_LE(c[0], 170.0 * (1 + 1e-7));
    }
  }
}

}  // namespace
}  // namespace foid
