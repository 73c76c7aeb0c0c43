// Sweeps of the input design over power bounds (docs/design.md §1, "Design": the recovery ladder
// and certified infeasibility): the paper's three models and two more plants, objectives A, D, E
// and min-power, FIR lengths m, the application set constrained and only checked, both backends.
// For every design:
//   - a feasible one ends optimal (check mode: every bound; constrained: δ above the
//     least-costly power P*);
//   - a bound below P* ends primal-infeasible, certified, and none above does;
//   - DSDP and CSDP, each with its own ladder, agree to 1e-6 relative on the objective.
// It also counts what the first attempt alone (DesignSolverOptions::recover = false) would have
// reported, per backend, and prints both failure rates.
//
// CI runs a coarse grid (6 bounds per combination, 3 at m = 80, which is skipped under
// AddressSanitizer);
// the full grid (200 bounds, m ∈ {10, 20, 40, 80}) runs with
//   FOID_DESIGN_SWEEP=full build/tests/design_sweep_test
// (FOID_DESIGN_SWEEP=N for N bounds, FOID_DESIGN_SWEEP_FIR=m for one FIR length,
// FOID_DESIGN_SWEEP_OBJECTIVE=A|D|E for one objective; with OPENBLAS_NUM_THREADS=1, as the
// workers run: threaded OpenBLAS spends these small solves in sched_yield). The
// printed table gives failures per backend for the first attempt alone and for the ladder.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/design/input_design.h"
#include "core/model/continuous_model.h"
#include "core/model/zero_order_hold.h"

namespace foid {
namespace {

struct SweepModel {
  std::string name;
  DiscreteOeModel model;
  std::vector<int> free;
  double gamma = 100.0;
};

DiscreteOeModel Discretize(const FractionalTransferFunction& plant, int pairs) {
  OraOptions ora;
  ora.pairs = pairs;
  return OeModelFromStateSpace(
      DiscretizeZeroOrderHold(ApproximateFractionalPlant(plant, ora).state_space, 0.05));
}

std::vector<int> Numerator(const DiscreteOeModel& model) {
  std::vector<int> free;
  for (int i = 0; i < model.numerator_terms(); ++i) free.push_back(i);
  return free;
}

std::vector<int> All(const DiscreteOeModel& model) {
  std::vector<int> free;
  for (int i = 0; i < model.parameters(); ++i) free.push_back(i);
  return free;
}

// The paper's models as examples/paper_experiment_alpha_{1.0,0.9,1.1}.json define them (k = 1,
// T = 1 s, one pair on [0.1, 100] rad/s, Ts = 0.05 s); 1/(s^1.2 + 1) with every parameter free and
// γ = 2 (a first attempt that says infeasible where it is not); and 1/(s^0.5 + 1) with two pairs,
// numerator free.
std::vector<SweepModel> Models() {
  std::vector<SweepModel> models;
  for (const auto& [alpha, numerator_only] :
       std::vector<std::pair<double, bool>>{{1.0, false}, {0.9, true}, {1.1, false}}) {
    const DiscreteOeModel model = Discretize(FractionalInertialPlant(1.0, 1.0, alpha), 1);
    models.push_back({"alpha " + std::to_string(alpha).substr(0, 3), model,
                      numerator_only ? Numerator(model) : All(model), 100.0});
  }
  const DiscreteOeModel s12 = Discretize({{{1.0, 0.0}}, {{1.0, 1.2}, {1.0, 0.0}}}, 1);
  models.push_back({"1/(s^1.2+1)", s12, All(s12), 2.0});
  const DiscreteOeModel half = Discretize(FractionalInertialPlant(1.0, 1.0, 0.5), 2);
  models.push_back({"1/(s^0.5+1), 2 pairs", half, Numerator(half), 100.0});
  return models;
}

// FOID_DESIGN_SWEEP=full: 200 bounds; =N (a number): N bounds; unset: CI's 6.
int BoundCount() {
  const char* value = std::getenv("FOID_DESIGN_SWEEP");
  if (value == nullptr || *value == '\0') return 6;
  if (std::string(value) == "full") return 200;
  return std::max(2, std::atoi(value));
}
bool FullSweep() { return BoundCount() > 6; }

// FOID_DESIGN_SWEEP_FIR=m restricts the sweep to one FIR length.
std::vector<int> FirLengths() {
  if (const char* value = std::getenv("FOID_DESIGN_SWEEP_FIR"); value != nullptr && *value) {
    return {std::atoi(value)};
  }
#if defined(__SANITIZE_ADDRESS__)
  if (!FullSweep()) return {10, 20, 40};  // m = 80 is the slow part; the normal build runs it
#endif
  return {10, 20, 40, 80};
}

// FOID_DESIGN_SWEEP_OBJECTIVE=A, D or E restricts the sweep to one objective (min-power,
// the least-costly power P*, is solved for every model and m).
std::vector<DesignObjective> Objectives() {
  const std::vector<DesignObjective> all = {DesignObjective::kAOptimal,
                                            DesignObjective::kDOptimal,
                                            DesignObjective::kEOptimal};
  const char* value = std::getenv("FOID_DESIGN_SWEEP_OBJECTIVE");
  if (value == nullptr || *value == '\0') return all;
  for (const DesignObjective objective : all) {
    if (std::string(value) == ToString(objective)) return {objective};
  }
  ADD_FAILURE() << "FOID_DESIGN_SWEEP_OBJECTIVE must be A, D or E (got " << value << ")";
  return {};
}

// A geometric grid from 0.1 to 2000 (the issue's); the bounds the issue names are tested
// one by one below. CI gives m = 80 (the slow part: ~70 % of the time) 3 bounds.
std::vector<double> PowerBounds(int fir_length) {
  const int count = fir_length >= 80 && !FullSweep() ? 3 : BoundCount();
  std::vector<double> bounds;
  for (int i = 0; i < count; ++i) bounds.push_back(0.1 * std::pow(2e4, i / (count - 1.0)));
  return bounds;
}

ApplicationRequirement Requirement(const SweepModel& model) {
  return {model.gamma, 0.95,
          ApplicationHessian(model.model, model.free, ApplicationCriterion::kRelativeFrequencyError)};
}

// The cases: an A-optimal design at power bound δ with the application constrained.
InputDesignProblem AOptimalWithin(const SweepModel& model, double bound) {
  InputDesignProblem problem;
  problem.objective = DesignObjective::kAOptimal;
  problem.power_bound = bound;
  problem.application = Requirement(model);
  return problem;
}

// The ladder's attempts, for a failure message.
std::string Attempts(const InputDesign& design) {
  std::string text;
  for (const SolverAttempt& attempt : design.attempts) {
    text += attempt.name + " " + attempt.variant + " (" + std::to_string(attempt.iterations) +
            " iterations): " + attempt.message + ". ";
  }
  return text;
}

constexpr SdpBackend kBackends[] = {SdpBackend::kDsdp, SdpBackend::kCsdp};

// Failure counts per backend: first attempt alone, and with the ladder.
struct Tally {
  int designs = 0;
  int first_try_failures = 0;
  int failures = 0;
};

bool FirstTryRight(const InputDesign& design, bool feasible) {
  const SdpStatus first = design.attempts.front().status;
  if (feasible) return first == SdpStatus::kOptimal || first == SdpStatus::kInaccurate;
  return first == SdpStatus::kPrimalInfeasible;
}

// P* is computed here to 1e-6 relative (LeastCostlyPower holds DSDP and CSDP to it), and
// DesignInput certifies δ infeasible only when its own P* exceeds δ by more than
// kPowerCertificateTolerance: a bound within the sum of the two of P* is decided by neither.
// (Measured: at δ = P*(1 − 1e-6) some designs end inaccurate, at P*(1 ± 3e-6) every one is
// decided: BoundsJustOutsideTheBandAreDecided.)
constexpr double kLeastCostlyAgreement = 1e-6;
constexpr double kBoundaryBand = kLeastCostlyAgreement + kPowerCertificateTolerance;

class DesignSweep : public ::testing::Test {
 protected:
  static void TearDownTestSuite() {
    std::printf("design sweep (%d bounds): failures per backend, first attempt -> ladder\n",
                BoundCount());
    for (const auto& [key, tally] : tallies_) {
      std::printf("  %-26s %-5s designs %5d  first try %4d (%.2f %%)  ladder %4d\n",
                  key.first.c_str(), key.second.c_str(), tally.designs,
                  tally.first_try_failures, 100.0 * tally.first_try_failures / tally.designs,
                  tally.failures);
    }
    for (const auto& [objective, deviation] : largest_deviation_) {
      std::printf("  %s: largest relative DSDP-CSDP difference %.2e (%d designs both solved)\n",
                  objective.c_str(), deviation, compared_[objective]);
    }
  }

  void Count(const std::string& group, SdpBackend backend, const InputDesign& design,
             bool feasible) {
    Tally& tally = tallies_[{group, ToString(backend)}];
    ++tally.designs;
    if (!FirstTryRight(design, feasible)) ++tally.first_try_failures;
    const bool right = feasible ? design.status == SdpStatus::kOptimal
                                : design.status == SdpStatus::kPrimalInfeasible &&
                                      !design.certificate.empty();
    if (!right) ++tally.failures;
  }

  static std::map<std::pair<std::string, std::string>, Tally> tallies_;
  static std::map<std::string, double> largest_deviation_;  // DSDP vs CSDP, per objective
  static std::map<std::string, int> compared_;  // designs both backends solved, per objective
};
std::map<std::pair<std::string, std::string>, Tally> DesignSweep::tallies_;
std::map<std::string, double> DesignSweep::largest_deviation_;
std::map<std::string, int> DesignSweep::compared_;

double LeastCostlyPower(const FisherInformationBasis& basis, const ApplicationRequirement& app,
                        const std::string& label) {
  InputDesignProblem problem;
  problem.objective = DesignObjective::kMinPower;
  problem.application = app;
  double powers[2] = {0.0, 0.0};
  for (int b = 0; b < 2; ++b) {
    const InputDesign design = DesignInput(basis, problem, {kBackends[b], true});
    EXPECT_EQ(design.status, SdpStatus::kOptimal) << label << " " << design.reason;
    powers[b] = design.power;
  }
  EXPECT_NEAR(powers[0], powers[1], kLeastCostlyAgreement * powers[0])
      << label << " least-costly power";
  return powers[0];
}

TEST_F(DesignSweep, EveryFeasibleDesignIsOptimalAndEveryInfeasibleOneCertified) {
  for (const SweepModel& model : Models()) {
    for (const int m : FirLengths()) {
      const std::vector<double> bounds = PowerBounds(m);
      const FisherInformationBasis basis = ComputeFisherInformationBasis(model.model, model.free, 0.1, m);
      const ApplicationRequirement app = Requirement(model);
      const std::string where = model.name + ", m = " + std::to_string(m);
      const auto start = std::chrono::steady_clock::now();  // printed, never asserted
      const double least_costly = LeastCostlyPower(basis, app, where);
      int excluded = 0;  // designs within kBoundaryBand of P*
      for (const DesignObjective objective : Objectives()) {
        for (const bool constrained : {true, false}) {
          const std::string group = model.name + " " + ToString(objective) +
                                    (constrained ? " constrain" : " check");
          for (const double bound : bounds) {
            const double relative = bound / least_costly - 1.0;
            if (constrained && std::abs(relative) < kBoundaryBand) {
              ++excluded;
              continue;
            }
            const bool feasible = !constrained || relative > 0.0;
            InputDesignProblem problem;
            problem.objective = objective;
            problem.power_bound = bound;
            if (constrained) problem.application = app;
            InputDesign designs[2];
            for (int b = 0; b < 2; ++b) {
              designs[b] = DesignInput(basis, problem, {kBackends[b], true});
              Count(group, kBackends[b], designs[b], feasible);
              const InputDesign& design = designs[b];
              const std::string label = where + ", " + group + ", δ = " + std::to_string(bound) +
                                        ", " + ToString(kBackends[b]) + ": " + design.reason;
              if (feasible) {
                EXPECT_EQ(design.status, SdpStatus::kOptimal) << label;
              } else {
                EXPECT_EQ(design.status, SdpStatus::kPrimalInfeasible) << label;
                EXPECT_EQ(design.certificate, "least-costly power") << label;
              }
            }
            // Compared only where each backend's own solve was accepted (a ladder that ended
            // on the other backend would compare a solver with itself).
            if (designs[0].status == SdpStatus::kOptimal &&
                designs[1].status == SdpStatus::kOptimal &&
                designs[0].solver != designs[1].solver) {
              ++compared_[ToString(objective)];
              const double a = designs[0].objective_value;
              const double c = designs[1].objective_value;
              // log det M can be near 0: relative to 1 + |value| there.
              const double scale = objective == DesignObjective::kDOptimal ? 1.0 + std::abs(a)
                                                                           : std::abs(a);
              const double tolerance = 1e-6;
              EXPECT_NEAR(a, c, tolerance * scale)
                  << where << ", " << group << ", δ = " << bound << "; " << Attempts(designs[0])
                  << "; " << Attempts(designs[1]);
              double& largest = largest_deviation_[ToString(objective)];
              largest = std::max(largest, std::abs(a - c) / scale);
            }
          }
        }
      }
      std::printf("[ timing ] %s: %.1f s (P* = %.6g, %d designs within the band)\n", where.c_str(),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                  least_costly, excluded);
    }
  }
}

// The bounds at which a backend's first attempt fails, one by one: the ladder must solve each.
TEST(DesignSweepCases, BoundsWhoseFirstAttemptFailsAreSolved) {
  const std::vector<SweepModel> models = Models();
  struct Case {
    int model;
    int m;
    double bound;
  };
  // α = 1.0 at δ = 7.2 (DSDP: numerical error), α = 0.9 just above P* = 266, 1/(s^1.2+1)
  // at m = 15: δ = 1532 (DSDP said infeasible), 0.6 (CSDP said infeasible). (α = 1.0 at
  // δ = 0.11, the other bound where DSDP's first attempt fails, lies below P* ≈ 0.865: the
  // next test.)
  for (const Case& c : {Case{0, 20, 7.2}, Case{1, 20, 268.0},
                        Case{1, 20, 327.0}, Case{1, 20, 343.0}, Case{3, 15, 1532.0},
                        Case{3, 15, 0.6}}) {
    const SweepModel& model = models[static_cast<std::size_t>(c.model)];
    const FisherInformationBasis basis = ComputeFisherInformationBasis(model.model, model.free, 0.1, c.m);
    const InputDesignProblem problem = AOptimalWithin(model, c.bound);
    for (const SdpBackend backend : kBackends) {
      const InputDesign design = DesignInput(basis, problem, {backend, true});
      EXPECT_EQ(design.status, SdpStatus::kOptimal)
          << model.name << " δ = " << c.bound << " " << ToString(backend) << ": " << design.reason;
      ASSERT_TRUE(design.application.has_value());
      EXPECT_GE(design.application->margin, -1e-6);
    }
  }
}

TEST(DesignSweepCases, EOptimalBackendsAgreeWhereTheWhiteningAmplifiedTheResidual) {
  // 1/(s^0.5+1), two pairs, m = 10, δ = 605.777 (a point of the full grid), application
  // constrained: CSDP's first point, within its feasibility tolerance 1e-9 in the whitened
  // LMI, had λ_min 2.8e-5 below DSDP's before E was re-whitened at its first point
  // (design_recovery.cc); since the application block is divided by N both backends'
  // first points agree here, and the case stays as a regression test of either.
  const SweepModel model = Models()[4];
  const FisherInformationBasis basis = ComputeFisherInformationBasis(model.model, model.free, 0.1, 10);
  InputDesignProblem problem = AOptimalWithin(model, 605.77704203964277);
  problem.objective = DesignObjective::kEOptimal;
  InputDesign designs[2];
  for (int b = 0; b < 2; ++b) {
    designs[b] = DesignInput(basis, problem, {kBackends[b], true});
    ASSERT_EQ(designs[b].status, SdpStatus::kOptimal) << designs[b].reason;
  }
  ASSERT_NE(designs[0].solver, designs[1].solver);
  EXPECT_NEAR(designs[0].objective_value, designs[1].objective_value,
              1e-6 * designs[0].objective_value);
}

TEST(DesignSweepCases, BoundsJustOutsideTheBandAreDecided) {
  // δ = P*(1 ± 1.5 band): every objective, both backends, is optimal above and certified
  // infeasible below, so the sweep's excluded band is no wider than P*'s own tolerance.
  const std::vector<SweepModel> models = Models();
  for (const int index : {0, 3}) {  // α = 1.0 (two parameters), 1/(s^1.2+1) (four)
    const SweepModel& model = models[static_cast<std::size_t>(index)];
    const FisherInformationBasis basis = ComputeFisherInformationBasis(model.model, model.free, 0.1, 20);
    const double least_costly = LeastCostlyPower(basis, Requirement(model), model.name);
    for (const double side : {-1.0, 1.0}) {
      const double bound = least_costly * (1.0 + side * 1.5 * kBoundaryBand);
      for (const DesignObjective objective :
           {DesignObjective::kAOptimal, DesignObjective::kDOptimal, DesignObjective::kEOptimal}) {
        InputDesignProblem problem = AOptimalWithin(model, bound);
        problem.objective = objective;
        for (const SdpBackend backend : kBackends) {
          const InputDesign design = DesignInput(basis, problem, {backend, true});
          const std::string label = model.name + " " + ToString(objective) + " " +
                                    ToString(backend) + " δ = P*(1 " + (side > 0 ? "+" : "−") +
                                    " 3e-6): " + design.reason;
          if (side > 0) {
            EXPECT_EQ(design.status, SdpStatus::kOptimal) << label;
          } else {
            EXPECT_EQ(design.status, SdpStatus::kPrimalInfeasible) << label;
            EXPECT_EQ(design.certificate, "least-costly power") << label;
          }
        }
      }
    }
  }
}

TEST(DesignSweepCases, ABoundBelowTheLeastCostlyPowerIsCertified) {
  // α = 1.0, m = 20, δ = 0.11: DSDP's first attempt "converges" far outside the constraints
  // (residual 3.4); taken at its word, that would be "infeasible" without proof.
  const SweepModel model = Models()[0];
  const FisherInformationBasis basis = ComputeFisherInformationBasis(model.model, model.free, 0.1, 20);
  const InputDesignProblem problem = AOptimalWithin(model, 0.11);
  for (const SdpBackend backend : kBackends) {
    const InputDesign design = DesignInput(basis, problem, {backend, true});
    EXPECT_EQ(design.status, SdpStatus::kPrimalInfeasible) << design.reason;
    EXPECT_EQ(design.certificate, "least-costly power");
    ASSERT_TRUE(design.least_costly_power.has_value());
    EXPECT_GT(*design.least_costly_power, 0.11);
  }
}

TEST(DesignSweepCases, ABoundBelowTheLeastCostlyPowerNamesIt) {
  const SweepModel model = Models()[3];  // 1/(s^1.2+1), γ = 2, m = 15: P* ≈ 0.559
  const FisherInformationBasis basis = ComputeFisherInformationBasis(model.model, model.free, 0.1, 15);
  const InputDesignProblem problem = AOptimalWithin(model, 0.5);
  for (const SdpBackend backend : kBackends) {
    const InputDesign design = DesignInput(basis, problem, {backend, true});
    EXPECT_EQ(design.status, SdpStatus::kPrimalInfeasible) << design.reason;
    EXPECT_EQ(design.field, "design.power_bound");
    ASSERT_TRUE(design.least_costly_power.has_value());
    EXPECT_GT(*design.least_costly_power, 0.5);
    EXPECT_NE(design.reason.find("is below the least-costly power"), std::string::npos)
        << design.reason;
    EXPECT_TRUE(design.c.empty());
  }
}

}  // namespace
}  // namespace foid
