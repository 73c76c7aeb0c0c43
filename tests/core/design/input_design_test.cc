#include "core/design/input_design.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/model/continuous_model.h"
#include "core/simulation/input_realization.h"
#include "core/invalid_argument.h"
#include "core/sdp/csdp_solver.h"
#include "core/sdp/dsdp_solver.h"
#include "core/model/zero_order_hold.h"

namespace foid {
namespace {

// The paper's models: k = 1, T = 1 s, one pair on [0.1, 100] rad/s, Ts = 0.05 s, λ0 = 0.1.
struct PaperCase {
  DiscreteOeModel model;
  std::vector<int> free;
  FisherInformationBasis basis;
  ApplicationRequirement requirement;
};

PaperCase Paper(double alpha, std::vector<int> free, int fir_length = 20) {
  PaperCase c;
  c.model = OeModelFromStateSpace(DiscretizeZeroOrderHold(
      ApproximateFractionalPlant(FractionalInertialPlant(1.0, 1.0, alpha), {}).state_space, 0.05));
  c.free = std::move(free);
  c.basis = ComputeFisherInformationBasis(c.model, c.free, 0.1, fir_length);
  c.requirement = {100.0, 0.95,
                   ApplicationHessian(c.model, c.free, ApplicationCriterion::kRelativeFrequencyError)};
  return c;
}

InputDesignProblem Bounded(DesignObjective objective, double power) {
  InputDesignProblem problem;
  problem.objective = objective;
  problem.samples = 500;
  problem.power_bound = power;
  return problem;
}

// A random non-negative FIR spectrum of power `power`: the autocorrelation of a random MA
// filter (every such c is feasible for the SDP).
std::vector<double> RandomSpectrum(std::mt19937_64& engine, int m, double power) {
  std::normal_distribution<double> normal;
  std::vector<double> h(m);
  for (double& value : h) value = normal(engine);
  std::vector<double> c(m, 0.0);
  for (int k = 0; k < m; ++k)
    for (int i = 0; i + k < m; ++i) c[k] += h[i] * h[i + k];
  const double scale = power / c[0];
  for (double& value : c) value *= scale;
  return c;
}

double Objective(DesignObjective objective, const Eigen::MatrixXd& fim) {
  switch (objective) {
    case DesignObjective::kAOptimal: return fim.inverse().trace() / 500.0;
    case DesignObjective::kDOptimal: return std::log(fim.determinant());
    case DesignObjective::kEOptimal:
      return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(fim).eigenvalues()(0);
    case DesignObjective::kMinPower: break;
  }
  return 0.0;
}

TEST(DesignInput, DsdpAndCsdpAgreeOnEveryObjective) {
  const auto dsdp = MakeDsdpSolver();
  const auto csdp = MakeCsdpSolver();
  for (const PaperCase& paper : {Paper(1.0, {0, 1}), Paper(0.9, {0, 1}), Paper(1.1, {0, 1, 2, 3})}) {
    for (DesignObjective objective :
         {DesignObjective::kAOptimal, DesignObjective::kDOptimal, DesignObjective::kEOptimal}) {
      const InputDesign a = DesignInput(paper.basis, Bounded(objective, 170.0), *dsdp);
      const InputDesign b = DesignInput(paper.basis, Bounded(objective, 170.0), *csdp);
      ASSERT_EQ(a.status, SdpStatus::kOptimal) << ToString(objective) << " " << a.reason;
      ASSERT_EQ(b.status, SdpStatus::kOptimal) << ToString(objective) << " " << b.reason;
      // 1e-6 relative for every objective (E too, since its program is whitened: before,
      // the two solvers' λ_min differed by 2.5e-6 on the four-parameter α = 1.1 case).
      const double tolerance = 1e-6;
      EXPECT_NEAR(a.objective_value, b.objective_value, tolerance * std::abs(a.objective_value))
          << ToString(objective) << " with " << paper.free.size() << " free parameters, "
          << a.iterations << " DSDP iterations";
      EXPECT_NEAR(a.power, 170.0, 1e-6 * 170.0);  // more power always helps
    }
    InputDesignProblem least_costly;
    least_costly.objective = DesignObjective::kMinPower;
    least_costly.application = paper.requirement;
    const InputDesign a = DesignInput(paper.basis, least_costly, *dsdp);
    const InputDesign b = DesignInput(paper.basis, least_costly, *csdp);
    ASSERT_EQ(a.status, SdpStatus::kOptimal) << a.reason;
    ASSERT_EQ(b.status, SdpStatus::kOptimal) << b.reason;
    EXPECT_NEAR(a.power, b.power, 1e-6 * a.power);
  }
}

TEST(DesignInput, NoRandomFeasibleSpectrumBeatsTheOptimum) {
  std::mt19937_64 engine(2025);
  const auto dsdp = MakeDsdpSolver();
  const PaperCase paper = Paper(0.9, {0, 1});
  for (DesignObjective objective :
       {DesignObjective::kAOptimal, DesignObjective::kDOptimal, DesignObjective::kEOptimal}) {
    const InputDesign optimum = DesignInput(paper.basis, Bounded(objective, 1.0), *dsdp);
    ASSERT_EQ(optimum.status, SdpStatus::kOptimal);
    for (int trial = 0; trial < 500; ++trial) {
      const Eigen::MatrixXd fim = FisherInformation(paper.basis, RandomSpectrum(engine, 20, 1.0));
      const double value = Objective(objective, fim);
      if (objective == DesignObjective::kAOptimal) {
        EXPECT_GE(value, optimum.objective_value * (1 - 1e-7));
      } else {
        EXPECT_LE(value, optimum.objective_value + 1e-7 * std::abs(optimum.objective_value));
      }
    }
  }
}

TEST(DesignInput, LeastCostlyDesignSitsOnTheApplicationBoundary) {
  const auto dsdp = MakeDsdpSolver();
  for (const PaperCase& paper : {Paper(1.0, {0, 1}), Paper(0.9, {0, 1})}) {
    InputDesignProblem problem;
    problem.objective = DesignObjective::kMinPower;
    problem.application = paper.requirement;
    const InputDesign design = DesignInput(paper.basis, problem, *dsdp);
    ASSERT_EQ(design.status, SdpStatus::kOptimal);
    ASSERT_TRUE(design.application.has_value());
    // The LMI holds (to solver accuracy) and is active: a little less power breaks it.
    EXPECT_GT(design.application->margin, -1e-6);
    EXPECT_LT(design.application->margin, 1e-5);
    std::vector<double> less = design.c;
    for (double& value : less) value *= 0.999;
    EXPECT_FALSE(CheckApplication(paper.basis, less, 500, paper.requirement).satisfied);
    // An A-optimal design of the same power cannot need less than the least-costly power.
    const InputDesign a = DesignInput(paper.basis, Bounded(DesignObjective::kAOptimal, design.power), *dsdp);
    EXPECT_GE(CheckApplication(paper.basis, a.c, 500, paper.requirement).power_needed,
              design.power * (1 - 1e-6));
    // The spectrum is a spectrum.
    EXPECT_GE(SpectrumAt(design.c, 0.0), -1e-9 * design.power);
  }
}

TEST(DesignInput, PointwiseBoundKeepsTheSpectrumBelowIt) {
  const auto dsdp = MakeDsdpSolver();
  const PaperCase paper = Paper(1.0, {0, 1});
  InputDesignProblem problem;
  problem.objective = DesignObjective::kAOptimal;
  problem.spectrum_bound = 2.0;
  const InputDesign design = DesignInput(paper.basis, problem, *dsdp);
  ASSERT_EQ(design.status, SdpStatus::kOptimal);
  EXPECT_LE(SpectrumMaximum(design.c), 2.0 * (1 + 1e-6));
  EXPECT_GT(design.power, 0.5);
}

TEST(DesignInput, InfeasibleBoundsAreAResultNotACrash) {
  for (const auto& solver : {MakeDsdpSolver(), MakeCsdpSolver()}) {
    const PaperCase paper = Paper(0.9, {0, 1});
    InputDesignProblem problem = Bounded(DesignObjective::kAOptimal, 1.0);
    problem.application = paper.requirement;  // needs ≈ 266, allowed 1
    const InputDesign design = DesignInput(paper.basis, problem, *solver);
    EXPECT_NE(design.status, SdpStatus::kOptimal) << solver->name();
    EXPECT_TRUE(design.c.empty());
    EXPECT_FALSE(design.reason.empty());
  }
}

TEST(DesignInput, LongFirFiltersSolve) {
  const auto dsdp = MakeDsdpSolver();
  for (int m : {2, 80, 200}) {
    const PaperCase paper = Paper(1.0, {0, 1}, m);
    const InputDesign design = DesignInput(paper.basis, Bounded(DesignObjective::kAOptimal, 1.0), *dsdp);
    EXPECT_EQ(design.status, SdpStatus::kOptimal) << m << " " << design.reason;
    EXPECT_EQ(static_cast<int>(design.c.size()), m);
  }
}

TEST(DesignInput, RejectsIllPosedProblems) {
  const auto dsdp = MakeDsdpSolver();
  const PaperCase paper = Paper(1.0, {0, 1});
  auto field_of = [&](const InputDesignProblem& problem) -> std::string {
    try {
      DesignInput(paper.basis, problem, *dsdp);
    } catch (const InvalidArgument& error) {
      return error.field();
    }
    return "";
  };
  InputDesignProblem unbounded;
  EXPECT_EQ(field_of(unbounded), "design.power_bound");
  EXPECT_EQ(field_of(Bounded(DesignObjective::kAOptimal, -1.0)), "design.power_bound");
  InputDesignProblem min_power;
  min_power.objective = DesignObjective::kMinPower;
  EXPECT_EQ(field_of(min_power), "design.application");
  InputDesignProblem bad = Bounded(DesignObjective::kAOptimal, 1.0);
  bad.application = paper.requirement;
  bad.application->gamma = 0.0;
  EXPECT_EQ(field_of(bad), "design.application.gamma");
  bad.application->gamma = 100.0;
  bad.application->confidence = 1.0;
  EXPECT_EQ(field_of(bad), "design.application.confidence");
  bad.application->confidence = 0.95;
  bad.application->hessian = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_EQ(field_of(bad), "design.application.hessian");
  bad.application->hessian = Eigen::Matrix2d{{1.0, 2.0}, {0.0, 1.0}};
  EXPECT_EQ(field_of(bad), "design.application.hessian");  // not symmetric
  bad.application->hessian = Eigen::Matrix2d{{1.0, 0.0}, {0.0, -1.0}};
  EXPECT_EQ(field_of(bad), "design.application.hessian");  // not PSD
}

TEST(ApplicationScale, UsesTheChiSquareQuantile) {
  // χ²_0.95(2) = −2 ln 0.05 = 5.9915 (closed form for two degrees of freedom).
  EXPECT_NEAR(ApplicationScale({100.0, 0.95, {}}, 2), 100.0 * -2.0 * std::log(0.05) / 2.0, 1e-9);
}

}  // namespace
}  // namespace foid
