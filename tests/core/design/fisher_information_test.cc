#include "core/design/fisher_information.h"

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/model/continuous_model.h"
#include "core/invalid_argument.h"
#include "core/model/zero_order_hold.h"

namespace foid {
namespace {

using Complex = std::complex<double>;

DiscreteOeModel PaperModel(double alpha, int pairs = 1) {
  OraOptions options;
  options.pairs = pairs;
  const ContinuousModel model =
      ApproximateFractionalPlant(FractionalInertialPlant(1, 1, alpha), options);
  return OeModelFromStateSpace(DiscretizeZeroOrderHold(model.state_space, 0.05));
}

DiscreteOeModel MakeModel(std::vector<double> b, std::vector<double> f, int delay) {
  DiscreteOeModel model;
  model.b = std::move(b);
  model.f = std::move(f);
  model.delay = delay;
  model.sampling_period_s = 1.0;
  return model;
}

// Σ c_i e^{−jωi}.
Complex LagPolynomialAt(const std::vector<double>& c, double omega) {
  Complex sum = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) sum += c[i] * std::polar(1.0, -omega * double(i));
  return sum;
}

// The oracle: ∂G/∂θ at e^{jω} straight from the formulas, independent of the realization.
Eigen::VectorXcd GradientAt(const DiscreteOeModel& model, const std::vector<int>& free,
                            double omega) {
  const int nb = model.numerator_terms();
  const Complex b = LagPolynomialAt(model.b, omega);
  const Complex f = LagPolynomialAt(model.f, omega);
  Eigen::VectorXcd gradient(static_cast<int>(free.size()));
  for (std::size_t r = 0; r < free.size(); ++r) {
    const int i = free[r] < nb ? free[r] : free[r] - nb + 1;
    const Complex shift = std::polar(1.0, -omega * double(model.delay + i));
    gradient(int(r)) = free[r] < nb ? shift / f : -shift * b / (f * f);
  }
  return gradient;
}

// (1/2π) ∫ weight(ω) Re{g g*} dω by the trapezoidal rule on 2^16 points; for a smooth
// periodic integrand it converges geometrically (here far below 1e-12).
Eigen::MatrixXd Quadrature(const DiscreteOeModel& model, const std::vector<int>& free,
                           const std::function<double(double)>& weight) {
  constexpr int kPoints = 1 << 16;
  const int p = static_cast<int>(free.size());
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(p, p);
  for (int n = 0; n < kPoints; ++n) {
    const double omega = 2.0 * std::numbers::pi * n / kPoints;
    const Eigen::VectorXcd g = GradientAt(model, free, omega);
    sum += weight(omega) * (g * g.adjoint()).real();
  }
  return sum / kPoints;
}

// Φu = |H|² for a seeded random MA filter H of m taps: c_k = Σ_t h_t h_{t+k}.
std::vector<double> RandomPositiveSpectrum(int m, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  std::vector<double> h(static_cast<std::size_t>(m));
  for (double& tap : h) tap = normal(generator);
  std::vector<double> c(static_cast<std::size_t>(m), 0.0);
  for (int k = 0; k < m; ++k) {
    for (int t = 0; t + k < m; ++t) c[k] += h[t] * h[t + k];
  }
  return c;
}

double Spectrum(const std::vector<double>& c, double omega) {
  double value = c[0];
  for (std::size_t k = 1; k < c.size(); ++k) value += 2.0 * c[k] * std::cos(double(k) * omega);
  return value;
}

// y = num/den x (den[0] = 1) from rest, by the difference equation.
std::vector<double> Filter(const std::vector<double>& num, const std::vector<double>& den,
                           const std::vector<double>& x) {
  std::vector<double> y(x.size(), 0.0);
  for (int t = 0; t < int(x.size()); ++t) {
    double value = 0.0;
    for (int i = 0; i < int(num.size()) && i <= t; ++i) value += num[i] * x[t - i];
    for (int j = 1; j < int(den.size()) && j <= t; ++j) value -= den[j] * y[t - j];
    y[t] = value;
  }
  return y;
}

// (1/λ0) Σ_t γ_t γ_tᵀ over `length` terms, γ by scalar recursions: w = δ/F, v = q^{−nk}B/F w,
// γ_{b_i}(t) = w(t−nk−i), γ_{f_i}(t) = −v(t−i). (The same sum through the expanded F²
// recursion is off by 1e-8 for the 4-pair model: its double poles near 0.995 amplify
// rounding, which is why the library never expands F².)
Eigen::MatrixXd ImpulseSumFim(const DiscreteOeModel& model, const std::vector<int>& free,
                              double noise_variance, int length) {
  const int nb = model.numerator_terms();
  std::vector<double> impulse(static_cast<std::size_t>(length), 0.0);
  impulse[0] = 1.0;
  const std::vector<double> w = Filter({1.0}, model.f, impulse);
  std::vector<double> delayed_b(static_cast<std::size_t>(model.delay), 0.0);
  delayed_b.insert(delayed_b.end(), model.b.begin(), model.b.end());
  const std::vector<double> v = Filter(delayed_b, model.f, w);
  const int p = static_cast<int>(free.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(p, p);
  for (int t = 0; t < length; ++t) {
    Eigen::VectorXd g(p);
    for (int r = 0; r < p; ++r) {
      const bool numerator = free[r] < nb;
      const int lag = numerator ? model.delay + free[r] : free[r] - nb + 1;
      const double value = t < lag ? 0.0 : (numerator ? w[t - lag] : -v[t - lag]);
      g(r) = value;
    }
    m += g * g.transpose();
  }
  return m / noise_variance;
}

// Frobenius-norm relative error, recorded in the XML report (--gtest_output=xml).
double RelativeError(const Eigen::MatrixXd& value, const Eigen::MatrixXd& reference,
                     const std::string& label) {
  const double error = (value - reference).norm() / reference.norm();
  ::testing::Test::RecordProperty(label, FormatValue(error));
  return error;
}

std::string Label(double alpha) {
  return "alpha_" + std::to_string(std::lround(alpha * 10)) + "_tenths";
}

struct PaperCase {
  double alpha;
  std::vector<int> free;
};
const std::vector<PaperCase> kPaperCases = {
    {1.0, {0, 1}}, {0.9, {0, 1}}, {1.1, {0, 1, 2, 3}}};

// (a) Φu-weighted FIM: exact basis vs dense quadrature, relative error ≤ 1e-8.
TEST(FisherInformationBasis, MatchesQuadratureForRandomSpectrum) {
  constexpr int kFirLength = 20;
  constexpr double kNoiseVariance = 0.1;
  for (const PaperCase& paper : kPaperCases) {
    const DiscreteOeModel model = PaperModel(paper.alpha);
    const std::vector<double> c = RandomPositiveSpectrum(kFirLength, 20250101u);
    const FisherInformationBasis basis =
        ComputeFisherInformationBasis(model, paper.free, kNoiseVariance, kFirLength);
    ASSERT_EQ(basis.terms.size(), std::size_t{kFirLength});
    const Eigen::MatrixXd exact = FisherInformation(basis, c);
    const Eigen::MatrixXd reference =
        Quadrature(model, paper.free, [&](double w) { return Spectrum(c, w); }) / kNoiseVariance;
    EXPECT_LE(RelativeError(exact, reference, Label(paper.alpha)), 1e-8)
        << "alpha " << paper.alpha;
  }
}

// (b) White input: M_0 vs a 20000-term impulse-response sum, relative error ≤ 1e-10.
TEST(FisherInformationBasis, WhiteInputMatchesImpulseResponseSum) {
  constexpr double kNoiseVariance = 0.01;
  for (const PaperCase& paper : kPaperCases) {
    const DiscreteOeModel model = PaperModel(paper.alpha);
    std::vector<double> white(5, 0.0);
    white[0] = 1.0;
    const Eigen::MatrixXd exact = FisherInformation(
        ComputeFisherInformationBasis(model, paper.free, kNoiseVariance, 5), white);
    const Eigen::MatrixXd reference = ImpulseSumFim(model, paper.free, kNoiseVariance, 20000);
    EXPECT_LE(RelativeError(exact, reference, Label(paper.alpha)), 1e-10)
        << "alpha " << paper.alpha;
  }
}

// A larger, slower model (4 pairs, poles up to ≈ 0.995) exercises the Lyapunov solver on a
// 20-state realization with repeated poles.
TEST(FisherInformationBasis, ManyPairModelMatchesImpulseResponseSum) {
  const DiscreteOeModel model = PaperModel(0.5, 4);
  std::vector<int> free(static_cast<std::size_t>(model.parameters()));
  for (std::size_t i = 0; i < free.size(); ++i) free[i] = int(i);
  const Eigen::MatrixXd exact = ComputeFisherInformationBasis(model, free, 1.0, 2).terms[0];
  const Eigen::MatrixXd reference = ImpulseSumFim(model, free, 1.0, 20000);
  EXPECT_LE(RelativeError(exact, reference, "four_pairs"), 1e-10);
}

// (c) G = b q⁻¹/(1 + f q⁻¹), b free, white unit input: M_0 = (1/λ0)/(1 − f²).
TEST(FisherInformationBasis, FirstOrderClosedForm) {
  constexpr double kF = -0.7;
  constexpr double kNoiseVariance = 0.5;
  const FisherInformationBasis basis =
      ComputeFisherInformationBasis(MakeModel({0.3}, {1.0, kF}, 1), {0}, kNoiseVariance, 3);
  EXPECT_NEAR(basis.terms[0](0, 0), 1.0 / kNoiseVariance / (1.0 - kF * kF), 1e-13);
  // The lag-k term is 2 Σ_t γ_t γ_{t+k} = 2 (−f)^k/(1 − f²)/λ0.
  EXPECT_NEAR(basis.terms[2](0, 0), 2.0 * kF * kF / kNoiseVariance / (1.0 - kF * kF), 1e-13);
}

// (d) Application Hessians vs quadrature, relative error ≤ 1e-8, including B with zeros
// outside the unit circle (real and complex) and a leading zero in B.
TEST(ApplicationHessian, MatchesQuadrature) {
  struct Case {
    DiscreteOeModel model;
    std::vector<int> free;
  };
  std::vector<Case> cases;
  for (const PaperCase& paper : kPaperCases) cases.push_back({PaperModel(paper.alpha), {}});
  cases.push_back({MakeModel({1.0, -2.0}, {1.0, -0.5}, 1), {}});
  cases.push_back({MakeModel({0.0, 1.0, -2.0}, {1.0, -0.5}, 0), {}});
  cases.push_back({MakeModel({1.0, 0.5, 1.69}, {1.0, -1.2, 0.5}, 2), {}});
  for (Case& entry : cases) {
    for (int i = 0; i < entry.model.parameters(); ++i) entry.free.push_back(i);
  }
  cases.push_back({MakeModel({1.0, 0.5, 1.69}, {1.0, -1.2, 0.5}, 2), {3, 0}});
  for (std::size_t index = 0; index < cases.size(); ++index) {
    const DiscreteOeModel& model = cases[index].model;
    const std::vector<int>& free = cases[index].free;
    const std::string label = "case_" + std::to_string(index);
    const Eigen::MatrixXd absolute =
        ApplicationHessian(model, free, ApplicationCriterion::kFrequencyError);
    const Eigen::MatrixXd absolute_reference =
        2.0 * Quadrature(model, free, [](double) { return 1.0; });
    EXPECT_LE(RelativeError(absolute, absolute_reference, label + "_absolute"), 1e-8) << label;
    const Eigen::MatrixXd relative =
        ApplicationHessian(model, free, ApplicationCriterion::kRelativeFrequencyError);
    const Eigen::MatrixXd relative_reference = 2.0 * Quadrature(model, free, [&](double w) {
      return std::norm(LagPolynomialAt(model.f, w)) / std::norm(LagPolynomialAt(model.b, w));
    });
    EXPECT_LE(RelativeError(relative, relative_reference, label + "_relative"), 1e-8) << label;
  }
}

void ExpectInvalid(const std::function<void()>& call, const std::string& field) {
  try {
    call();
    ADD_FAILURE() << "no InvalidArgument for " << field;
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), field) << error.what();
  }
}

// (e) Caller errors name the field.
TEST(FisherInformationBasis, RejectsBadInput) {
  const DiscreteOeModel good = MakeModel({0.3}, {1.0, -0.7}, 1);
  const auto basis = [](const DiscreteOeModel& model, std::vector<int> free, double lambda,
                        int m) {
    return [=] { ComputeFisherInformationBasis(model, free, lambda, m); };
  };
  ExpectInvalid(basis(good, {0}, 0.0, 20), "noise_variance");
  ExpectInvalid(basis(good, {0}, -1.0, 20), "noise_variance");
  ExpectInvalid(basis(good, {0}, std::nan(""), 20), "noise_variance");
  ExpectInvalid(basis(good, {0}, INFINITY, 20), "noise_variance");
  ExpectInvalid(basis(good, {0}, 1.0, 1), "design.fir_length");
  ExpectInvalid(basis(good, {0}, 1.0, 1001), "design.fir_length");
  ExpectInvalid(basis(good, {2}, 1.0, 20), "model.free");
  ExpectInvalid(basis(good, {-1}, 1.0, 20), "model.free");
  ExpectInvalid(basis(good, {}, 1.0, 20), "model.free");
  ExpectInvalid(basis(good, {1, 1}, 1.0, 20), "model.free");
  ExpectInvalid(basis(MakeModel({0.3}, {1.0, -1.1}, 1), {0}, 1.0, 20), "model.f");
  ExpectInvalid(basis(MakeModel({0.3}, {1.0, -2.0, 1.0}, 1), {0}, 1.0, 20), "model.f");
  ExpectInvalid(basis(MakeModel({0.3}, {2.0, 0.1}, 1), {0}, 1.0, 20), "model.f");
  ExpectInvalid(basis(MakeModel({}, {1.0, 0.1}, 1), {0}, 1.0, 20), "model.b");
  ExpectInvalid(basis(MakeModel({0.3}, {1.0, 0.1}, -1), {0}, 1.0, 20), "model.delay");

  const FisherInformationBasis valid = ComputeFisherInformationBasis(good, {0, 1}, 1.0, 4);
  ExpectInvalid([&] { FisherInformation(valid, {1.0, 0.0}); }, "design.spectrum");
  ExpectInvalid([&] { FisherInformation(valid, {1.0, 0.0, NAN, 0.0}); }, "design.spectrum");
}

TEST(ApplicationHessian, RejectsBadInput) {
  const auto relative = [](const DiscreteOeModel& model) {
    return [=] {
      ApplicationHessian(model, {0}, ApplicationCriterion::kRelativeFrequencyError);
    };
  };
  ExpectInvalid(relative(MakeModel({1.0, -1.0}, {1.0, -0.5}, 1)), "design.application.criterion");
  ExpectInvalid(relative(MakeModel({1.0, 0.0, 1.0}, {1.0, -0.5}, 0)),
                "design.application.criterion");
  ExpectInvalid(relative(MakeModel({0.0, 0.0}, {1.0, -0.5}, 0)), "design.application.criterion");
  ExpectInvalid(relative(MakeModel({1.0}, {1.0, -1.5}, 0)), "model.f");
  ExpectInvalid([] {
    ApplicationHessian(MakeModel({1.0}, {1.0, -0.5}, 0), {1, 5},
                       ApplicationCriterion::kFrequencyError);
  }, "model.free");
}

}  // namespace
}  // namespace foid
