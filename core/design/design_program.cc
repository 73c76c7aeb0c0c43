#include "core/design/design_program.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/invalid_argument.h"

namespace foid {
namespace {

using Expression = std::vector<SdpEntry>;  // a linear functional ⟨A, X⟩

// X(row, column) as a functional; an off-diagonal entry counts twice in ⟨A, X⟩, so ½.
Expression Element(int block, int row, int column, double coefficient = 1.0) {
  if (row > column) std::swap(row, column);
  return {{block, row, column, row == column ? coefficient : 0.5 * coefficient}};
}

void Append(Expression& sum, const Expression& term, double factor = 1.0) {
  for (SdpEntry entry : term) {
    entry.value *= factor;
    sum.push_back(entry);
  }
}

// coefficient · c_k(X_block), where c_k = Σ_i X(i, i+k).
void AppendSpectrumCoefficient(Expression& sum, int block, int m, int k, double coefficient) {
  if (coefficient == 0.0) return;
  for (int i = 0; i + k < m; ++i) Append(sum, Element(block, i, i + k, coefficient));
}

// Entry (p, q) of Σ_k c_k(X_g) basis_k.
Expression InformationEntry(const std::vector<Eigen::MatrixXd>& basis, int gram_block, int p,
                            int q) {
  Expression entry;
  const int m = static_cast<int>(basis.size());
  for (int k = 0; k < m; ++k) AppendSpectrumCoefficient(entry, gram_block, m, k, basis[k](p, q));
  return entry;
}

class ProgramBuilder {
 public:
  explicit ProgramBuilder(SemidefiniteProgram& sdp) : sdp_(sdp) {}

  // left − right = rhs
  void Equal(const Expression& left, const Expression& right, double rhs) {
    Expression row = left;
    Append(row, right, -1.0);
    sdp_.AddConstraint(std::move(row), rhs);
  }

  // block(offset+p, offset+q) − factor·M(c)(p, q) = rhs(p, q) for p ≤ q.
  void MatrixEqual(int block, int offset, const std::vector<Eigen::MatrixXd>& basis, int gram,
                   double information_factor, const Eigen::MatrixXd& rhs) {
    const int n = static_cast<int>(rhs.rows());
    for (int p = 0; p < n; ++p) {
      for (int q = p; q < n; ++q) {
        Expression row = Element(block, offset + p, offset + q);
        Append(row, InformationEntry(basis, gram, p, q), -information_factor);
        sdp_.AddConstraint(std::move(row), rhs(p, q));
      }
    }
  }

 private:
  SemidefiniteProgram& sdp_;
};

std::vector<Eigen::MatrixXd> Whitened(const std::vector<Eigen::MatrixXd>& terms,
                                      const Eigen::MatrixXd& inverse_factor) {
  std::vector<Eigen::MatrixXd> whitened;
  for (const Eigen::MatrixXd& term : terms) {
    const Eigen::MatrixXd t = inverse_factor * term * inverse_factor.transpose();
    whitened.push_back(0.5 * (t + t.transpose()));
  }
  return whitened;
}

// Tower of 2×2 blocks: t ≤ geometric mean of `values` (each a functional of X).
void AddGeometricMeanTower(SemidefiniteProgram& sdp, std::vector<Expression> values,
                           const Expression& t) {
  int width = 1;
  while (width < static_cast<int>(values.size())) width *= 2;
  while (static_cast<int>(values.size()) < width) values.push_back(t);  // gm(x, t…) ≥ t ⇔ gm(x) ≥ t
  ProgramBuilder builder(sdp);
  while (values.size() > 1) {
    std::vector<Expression> next;
    for (std::size_t j = 0; j + 1 < values.size(); j += 2) {
      const int block = sdp.AddBlock(2);  // [[a, v],[v, b]] ⪰ 0 ⇔ v² ≤ a b (a, b ≥ 0)
      builder.Equal(Element(block, 0, 0), values[j], 0.0);
      builder.Equal(Element(block, 1, 1), values[j + 1], 0.0);
      next.push_back(Element(block, 0, 1));
    }
    values = std::move(next);
  }
  builder.Equal(values[0], t, 0.0);
}

// An application LMI N M(c) ⪰ κV'' in whitened form: M̃_k = L⁻¹ M_k L⁻ᵀ and κṼ, L Lᵀ = M_0.
struct WhitenedApplication {
  std::vector<Eigen::MatrixXd> whitened;  // M̃_k
  Eigen::MatrixXd requirement;            // κṼ
};

// L⁻¹ with L Lᵀ = M_0 of `basis`; `field` is blamed when M_0 is singular.
Eigen::MatrixXd InverseWhiteFactor(const FisherInformationBasis& basis, const std::string& field) {
  const Eigen::LLT<Eigen::MatrixXd> cholesky(basis.terms[0]);
  Require(cholesky.info() == Eigen::Success, field,
          "the free parameters are not identifiable (the white-input Fisher information is "
          "singular)");
  const auto n = static_cast<Eigen::Index>(basis.free.size());
  return cholesky.matrixL().solve(Eigen::MatrixXd::Identity(n, n));
}

Eigen::MatrixXd WhitenedRequirement(const ApplicationRequirement& requirement, int parameters,
                                    const Eigen::MatrixXd& inverse_factor) {
  const Eigen::MatrixXd r = ApplicationScale(requirement, parameters) * inverse_factor *
                            requirement.hessian * inverse_factor.transpose();
  return 0.5 * (r + r.transpose());
}

// What every block builder needs: the whitened basis, the Gram block and the scale.
struct Formulation {
  const FisherInformationBasis& basis;
  const InputDesignProblem& problem;
  std::vector<Eigen::MatrixXd> whitened;  // M̃_k
  Eigen::MatrixXd inverse_factor;         // L⁻¹
  Eigen::VectorXd white_eigenvalues;      // of M_0
  Eigen::MatrixXd whitened_requirement;   // κṼ, empty without an application set
  const Eigen::MatrixXd* e_reference = nullptr;  // BuildDesignProgram's
  std::vector<WhitenedApplication> scenarios = {};  // of problem.scenarios, each by its own M_0^i
  // P̃ = L⁻¹ P L⁻ᵀ / (N σ): the prior P in the units of M̃(X), since N M(c) + P =
  // N σ L (M̃(X) + P̃) Lᵀ. Empty without a prior (so that no term changes a number).
  Eigen::MatrixXd whitened_prior = {};
  int m = 0;
  int n = 0;
  double sigma = 1.0;
  int gram = 0;
};

// S = M̃(c) − κṼ/(Nσ)  ⇔  S(p,q) − M̃(c)(p,q) = −κṼ(p,q)/(Nσ): N M̃(c) ⪰ κṼ/σ divided by N,
// so that these right-hand sides are O(1) like the power row's. CSDP measures infeasibility
// relative to ‖b‖; with κṼ/σ ∝ N in b, its point could overspend the power bound by 1e-6
// (relative) and gain as much in E.
// With a prior (nominal only): S = M̃(c) + P̃ − κṼ/(Nσ), so P̃ joins the right-hand side.
void AddApplicationBlock(const Formulation& f, const WhitenedApplication& application,
                         const Eigen::MatrixXd& whitened_prior, SemidefiniteProgram& sdp) {
  const int s = sdp.AddBlock(static_cast<int>(application.requirement.rows()));
  Eigen::MatrixXd rhs =
      -application.requirement / (f.sigma * static_cast<double>(f.problem.samples));
  if (whitened_prior.size() > 0) rhs += whitened_prior;
  ProgramBuilder(sdp).MatrixEqual(s, 0, application.whitened, f.gram, 1.0, rhs);
}

// The constant the information blocks of A and D equal beyond M̃(X): P̃, or 0 without a prior.
Eigen::MatrixXd InformationOffset(const Formulation& f) {
  if (f.whitened_prior.size() > 0) return f.whitened_prior;
  return Eigen::MatrixXd::Zero(f.n, f.n);
}

// The power, spectrum and application constraints (the objective-independent part).
void AddConstraints(const Formulation& f, SemidefiniteProgram& sdp) {
  Expression power;
  AppendSpectrumCoefficient(power, f.gram, f.m, 0, 1.0);
  if (f.problem.power_bound) {
    const int slack = sdp.AddBlock(1, true);
    Expression row = power;
    Append(row, Element(slack, 0, 0));
    sdp.AddConstraint(std::move(row), *f.problem.power_bound / f.sigma);
  }
  if (f.problem.spectrum_bound) {
    const int h = sdp.AddBlock(f.m);
    for (int k = 0; k < f.m; ++k) {
      Expression row;
      AppendSpectrumCoefficient(row, f.gram, f.m, k, 1.0);
      AppendSpectrumCoefficient(row, h, f.m, k, 1.0);
      sdp.AddConstraint(std::move(row), k == 0 ? *f.problem.spectrum_bound / f.sigma : 0.0);
    }
  }
  if (f.problem.application) {
    AddApplicationBlock(f, {f.whitened, f.whitened_requirement}, f.whitened_prior, sdp);
    for (const WhitenedApplication& scenario : f.scenarios)
      AddApplicationBlock(f, scenario, Eigen::MatrixXd(), sdp);
  }
}

void AddAOptimalObjective(const Formulation& f, SemidefiniteProgram& sdp) {
  // Q = L⁻¹/‖L⁻¹‖: the argmin is unchanged and tr W becomes O(1), which CSDP's relative
  // stopping tests need (unscaled, it stops at "reduced accuracy" 0.3 % off).
  const Eigen::MatrixXd q_matrix = f.inverse_factor / f.inverse_factor.norm();
  const int n = f.n;
  const int z = sdp.AddBlock(2 * n);
  for (int p = 0; p < n; ++p) {
    for (int q = 0; q < n; ++q) sdp.AddConstraint(Element(z, q, n + p), q_matrix(p, q));
  }
  ProgramBuilder(sdp).MatrixEqual(z, n, f.whitened, f.gram, 1.0, InformationOffset(f));
  for (int p = 0; p < n; ++p) Append(sdp.objective, Element(z, p, p));
}

void AddDOptimalObjective(const Formulation& f, SemidefiniteProgram& sdp) {
  ProgramBuilder builder(sdp);
  const int n = f.n;
  const int b = sdp.AddBlock(2 * n);
  builder.MatrixEqual(b, 0, f.whitened, f.gram, 1.0, InformationOffset(f));
  std::vector<Expression> diagonal;
  for (int p = 0; p < n; ++p) {
    for (int q = p + 1; q < n; ++q) {
      sdp.AddConstraint(Element(b, p, n + q), 0.0);      // Δ lower triangular
      sdp.AddConstraint(Element(b, n + p, n + q), 0.0);  // diag Δ block
    }
    builder.Equal(Element(b, n + p, n + p), Element(b, p, n + p), 0.0);
    diagonal.push_back(Element(b, p, n + p));
  }
  const int t = sdp.AddBlock(1, true);
  AddGeometricMeanTower(sdp, diagonal, Element(t, 0, 0));
  Append(sdp.objective, Element(t, 0, 0), -1.0);
}

// Returns λ_min of the reference R by which the LMI is whitened (t = λ_min(R) τ).
double AddEOptimalObjective(const Formulation& f, SemidefiniteProgram& sdp) {
  // M(c) ⪰ t I is congruent (by L⁻¹, L Lᵀ = R) to L⁻¹M(c)L⁻ᵀ ⪰ t L⁻¹L⁻ᵀ, so λ_min stays the
  // objective while the LMI's data are whitened: P = λ_min(R) L⁻¹L⁻ᵀ ⪯ I and, with
  // t = λ_min(R) τ, τ* = O(1), so the backends' gap tests (relative to 1 + |τ|) are relative
  // ones. R = M_0 (white input at the bound is τ = 1) unless a reference is given: the
  // congruence maps a residual r of the LMI to L r Lᵀ, up to λ_max(R)‖r‖ against
  // λ_min(R)τ, so DesignInput re-whitens by the FIM of its first point, whose λ_min is
  // nearly repeated (cond ≈ 1), when that point misses the dual bound (design_recovery.cc).
  // (Unwhitened, M(c)/λ_max(M_0) − τ I with τ* ≈ 1/cond(M_0) left CSDP 1.6e-4 below DSDP's
  // optimum on α = 1.1; unwhitened with a λ_min normalization, DSDP's point missed the
  // constraints by 2e-4 to 4e-4.)
  const Eigen::MatrixXd& reference = f.e_reference ? *f.e_reference : f.basis.terms[0];
  const Eigen::LLT<Eigen::MatrixXd> cholesky(reference);
  Require(cholesky.info() == Eigen::Success, "design.objective",
          "the E objective's reference information matrix is not positive definite");
  const int n = f.n;
  const Eigen::MatrixXd inverse_factor =
      cholesky.matrixL().solve(Eigen::MatrixXd::Identity(n, n));
  const std::vector<Eigen::MatrixXd> whitened =
      f.e_reference ? Whitened(f.basis.terms, inverse_factor) : f.whitened;
  const double lambda_min =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(reference, Eigen::EigenvaluesOnly)
          .eigenvalues()(0);
  const Eigen::MatrixXd inverse = inverse_factor * inverse_factor.transpose();
  const Eigen::MatrixXd p_matrix = lambda_min * 0.5 * (inverse + inverse.transpose());
  // With a prior the LMI is on M(c) + P/(Nσ): its congruence L⁻¹ (P/(Nσ)) L⁻ᵀ is the rhs.
  Eigen::MatrixXd prior_rhs = Eigen::MatrixXd::Zero(n, n);
  if (f.whitened_prior.size() > 0) {
    const Eigen::MatrixXd scaled =
        inverse_factor * f.problem.prior_information * inverse_factor.transpose() /
        (f.sigma * static_cast<double>(f.problem.samples));
    prior_rhs = 0.5 * (scaled + scaled.transpose());
  }
  const int s = sdp.AddBlock(n);
  const int t = sdp.AddBlock(1, true);
  for (int p = 0; p < n; ++p) {
    for (int q = p; q < n; ++q) {
      // S_E(p,q) + τ P(p,q) − (L⁻¹M(c)L⁻ᵀ)(p,q) = prior_rhs(p,q)
      Expression row = Element(s, p, q);
      Append(row, Element(t, 0, 0), p_matrix(p, q));
      Append(row, InformationEntry(whitened, f.gram, p, q), -1.0);
      sdp.AddConstraint(std::move(row), prior_rhs(p, q));
    }
  }
  Append(sdp.objective, Element(t, 0, 0), -1.0);
  return lambda_min;
}

Formulation Whiten(const FisherInformationBasis& basis, const InputDesignProblem& problem) {
  Formulation f{basis, problem, {}, {}, {}, {}};
  f.m = static_cast<int>(basis.terms.size());
  f.n = static_cast<int>(basis.free.size());
  const Eigen::MatrixXd& white = basis.terms[0];
  f.inverse_factor = InverseWhiteFactor(basis, "model.free");  // L⁻¹
  f.whitened = Whitened(basis.terms, f.inverse_factor);
  f.white_eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(white, Eigen::EigenvaluesOnly).eigenvalues();
  if (problem.application) {
    f.whitened_requirement = WhitenedRequirement(*problem.application, f.n, f.inverse_factor);
    for (std::size_t i = 0; i < problem.scenarios.size(); ++i) {
      const ScenarioRequirement& scenario = problem.scenarios[i];
      const Eigen::MatrixXd inverse = InverseWhiteFactor(
          scenario.basis, "design.robust.scenarios[" + std::to_string(i) + "]");
      f.scenarios.push_back(
          {Whitened(scenario.basis.terms, inverse),
           WhitenedRequirement(ScenarioApplication(*problem.application, scenario),
                               static_cast<int>(scenario.basis.free.size()), inverse)});
    }
  }
  return f;
}

}  // namespace

DesignProgram BuildDesignProgram(const FisherInformationBasis& basis,
                                 const InputDesignProblem& problem, double scale_factor,
                                 const Eigen::MatrixXd* e_reference) {
  Formulation f = Whiten(basis, problem);
  f.e_reference = e_reference;
  DesignProgram program;
  program.fir_length = f.m;
  program.condition_number = f.white_eigenvalues.maxCoeff() / f.white_eigenvalues.minCoeff();
  // σ: after division the binding bound is 1 (homogeneity makes the rescaling exact).
  if (problem.power_bound) program.scale = *problem.power_bound;
  else if (problem.spectrum_bound) program.scale = *problem.spectrum_bound;
  else program.scale = std::max(f.whitened_requirement.norm(), 1e-300) / problem.samples;
  program.scale *= scale_factor;
  f.sigma = program.scale;
  if (problem.prior_information.size() > 0) {
    const Eigen::MatrixXd p = f.inverse_factor * problem.prior_information *
                              f.inverse_factor.transpose() /
                              (f.sigma * static_cast<double>(problem.samples));
    f.whitened_prior = 0.5 * (p + p.transpose());
  }

  SemidefiniteProgram& sdp = program.sdp;
  program.gram_block = sdp.AddBlock(f.m);
  f.gram = program.gram_block;
  AddConstraints(f, sdp);
  switch (problem.objective) {
    case DesignObjective::kMinPower:
      AppendSpectrumCoefficient(sdp.objective, f.gram, f.m, 0, 1.0);
      break;
    case DesignObjective::kAOptimal: AddAOptimalObjective(f, sdp); break;
    case DesignObjective::kDOptimal: AddDOptimalObjective(f, sdp); break;
    case DesignObjective::kEOptimal:
      program.e_normalization = AddEOptimalObjective(f, sdp);
      break;
  }
  return program;
}

std::vector<double> ExtractSpectrum(const DesignProgram& program, const SdpSolution& solution) {
  const Eigen::MatrixXd& gram = solution.x[program.gram_block];
  std::vector<double> c(program.fir_length, 0.0);
  for (int k = 0; k < program.fir_length; ++k) {
    for (int i = 0; i + k < program.fir_length; ++i) c[k] += gram(i, i + k);
    c[k] *= program.scale;
  }
  return c;
}

}  // namespace foid
