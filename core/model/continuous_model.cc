#include "core/model/continuous_model.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Eigenvalues>

#include "core/invalid_argument.h"
#include "core/model/polynomial.h"

namespace foid {
namespace {

// A signal of the open loop, expressed as c·x + d·w in the states x built so far and the
// loop signal w.
struct Signal {
  Eigen::RowVectorXd c;
  double d = 0.0;
};

// Builds the open-loop system with input w block by block: each block reads one existing
// signal, appends its states, and yields its output as a new signal.
class OpenLoopBuilder {
 public:
  Signal LoopInput() const { return {Eigen::RowVectorXd::Zero(states()), 1.0}; }

  Signal Append(const StateSpace& block, const Signal& input) {
    const int old_states = states();
    const int new_states = block.states();
    const int total = old_states + new_states;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(total, total);
    a.topLeftCorner(old_states, old_states) = a_;
    a.block(old_states, 0, new_states, old_states) = block.b * Padded(input).c;
    a.bottomRightCorner(new_states, new_states) = block.a;
    Eigen::VectorXd b(total);
    b << b_, block.b * input.d;
    a_ = std::move(a);
    b_ = std::move(b);
    Signal output;
    output.c.resize(total);
    output.c << block.d * Padded(input).c.head(old_states), block.c;
    output.d = block.d * input.d;
    return output;
  }

  // Pads a signal made before later blocks were appended.
  Signal Padded(const Signal& signal) const {
    Signal padded{Eigen::RowVectorXd::Zero(states()), signal.d};
    padded.c.head(signal.c.size()) = signal.c;
    return padded;
  }

  void Accumulate(Signal& sum, const Signal& term, double coefficient) const {
    sum = Padded(sum);
    sum.c += coefficient * Padded(term).c;
    sum.d += coefficient * term.d;
  }

  int states() const { return static_cast<int>(a_.rows()); }
  const Eigen::MatrixXd& a() const { return a_; }
  const Eigen::VectorXd& b() const { return b_; }

 private:
  Eigen::MatrixXd a_ = Eigen::MatrixXd::Zero(0, 0);
  Eigen::VectorXd b_ = Eigen::VectorXd::Zero(0);
};

struct SplitOrder {
  int integer_part = 0;
  double fractional_part = 0.0;
};

SplitOrder Split(double order) {
  const double floor = std::floor(order);
  return {static_cast<int>(floor), order - floor};
}

// The terms c·s^{−m}·R_γ/R_{γ_L} that share one fractional part γ, as tap coefficients
// indexed by the integrator depth m, for the feedback (denominator) and the output
// (numerator).
struct OperatorGroup {
  std::vector<double> feedback_taps;
  std::vector<double> output_taps;
};

void AddTap(std::vector<double>& taps, int depth, double coefficient) {
  if (static_cast<int>(taps.size()) <= depth) taps.resize(depth + 1, 0.0);
  taps[depth] += coefficient;
}

// The plant's terms divided by the leading denominator coefficient and grouped by their
// fractional part γ, with tap depths counted from the leading order's integer part.
struct GroupedPlant {
  SplitOrder lead;
  std::map<double, OperatorGroup> groups;  // keyed by fractional part γ
};

GroupedPlant GroupByFractionalPart(const FractionalTransferFunction& plant) {
  const auto leading = std::max_element(
      plant.denominator.begin(), plant.denominator.end(),
      [](const FractionalTerm& l, const FractionalTerm& r) { return l.order < r.order; });
  GroupedPlant grouped;
  grouped.lead = Split(leading->order);
  const double lead_coefficient = leading->coefficient;
  for (const FractionalTerm& term : plant.denominator) {
    if (&term == &*leading) continue;
    const SplitOrder split = Split(term.order);
    AddTap(grouped.groups[split.fractional_part].feedback_taps,
           grouped.lead.integer_part - split.integer_part, term.coefficient / lead_coefficient);
  }
  for (const FractionalTerm& term : plant.numerator) {
    const SplitOrder split = Split(term.order);
    AddTap(grouped.groups[split.fractional_part].output_taps,
           grouped.lead.integer_part - split.integer_part, term.coefficient / lead_coefficient);
  }
  return grouped;
}

// Structure (why: fewest states without expanding polynomials): one chain of integrators on w,
// tapped at every depth the leading fractional part needs, and at the first depth of each other
// group; that group applies R_γ·R_{γ_L}⁻¹ there (R_{γ_L}⁻¹ is shared by the groups that start
// at the same depth) followed by its own tapped chain. The taps sum into the feedback D(s)·w
// and the output N(s)·w.
class OperatorRealization {
 public:
  OperatorRealization(SplitOrder lead, const OraOptions& options)
      : lead_(lead), options_(options) {}

  void AddGroup(double fractional_part, const OperatorGroup& group) {
    const int last = static_cast<int>(std::max(group.feedback_taps.size(),
                                               group.output_taps.size())) - 1;
    auto has_tap = [&](int m) {
      return (m < static_cast<int>(group.feedback_taps.size()) && group.feedback_taps[m] != 0.0) ||
             (m < static_cast<int>(group.output_taps.size()) && group.output_taps[m] != 0.0);
    };
    int first = 0;
    while (first < last && !has_tap(first)) ++first;
    if (fractional_part == lead_.fractional_part) {
      for (int m = first; m <= last; ++m) {
        if (has_tap(m)) AccumulateTaps(group, m, SharedTap(m));
      }
      return;
    }
    Signal tap = InverseLeadingAt(first);
    if (fractional_part > 0.0)
      tap = loop_.Append(FractionalPowerApproximation(fractional_part, options_), tap);
    for (int m = first; m <= last; ++m) {
      if (m > first) tap = loop_.Append(IntegratorChain(1), tap);
      AccumulateTaps(group, m, tap);
    }
  }

  // Closes w = u − feedback:  w = (u − C_f x)/(1 + D_f).
  StateSpace CloseLoop() const {
    const Signal feedback = loop_.Padded(feedback_);
    const Signal output = loop_.Padded(output_);
    const double denominator = 1.0 + feedback.d;
    Require(std::abs(denominator) > 1e-12, "plant.den",
            "the approximated transfer function is ill-posed (1 + D(∞) = 0)");
    StateSpace ss;
    ss.a = loop_.a() - loop_.b() * feedback.c / denominator;
    ss.b = loop_.b() / denominator;
    ss.c = output.c - output.d * feedback.c / denominator;
    ss.d = output.d / denominator;
    return ss;
  }

 private:
  Signal SharedTap(int depth) {
    while (static_cast<int>(shared_chain_.size()) <= depth)
      shared_chain_.push_back(loop_.Append(IntegratorChain(1), shared_chain_.back()));
    return shared_chain_[depth];
  }

  // R_{γ_L}⁻¹ applied at a shared depth, made once per depth.
  Signal InverseLeadingAt(int depth) {
    if (lead_.fractional_part == 0.0) return SharedTap(depth);
    auto found = inverse_leading_.find(depth);
    if (found != inverse_leading_.end()) return found->second;
    const Signal tap = SharedTap(depth);
    const Signal out = loop_.Append(
        Inverse(FractionalPowerApproximation(lead_.fractional_part, options_)), tap);
    inverse_leading_.emplace(depth, out);
    return out;
  }

  void AccumulateTaps(const OperatorGroup& group, int depth, const Signal& tap) {
    if (depth < static_cast<int>(group.feedback_taps.size()))
      loop_.Accumulate(feedback_, tap, group.feedback_taps[depth]);
    if (depth < static_cast<int>(group.output_taps.size()))
      loop_.Accumulate(output_, tap, group.output_taps[depth]);
  }

  SplitOrder lead_;
  OraOptions options_;
  OpenLoopBuilder loop_;
  std::vector<Signal> shared_chain_{loop_.LoopInput()};
  std::map<int, Signal> inverse_leading_;
  Signal feedback_{Eigen::RowVectorXd::Zero(0), 0.0};
  Signal output_{Eigen::RowVectorXd::Zero(0), 0.0};
};

// Poles, zeros and the printed polynomials of a realized model.
ContinuousModel DescribeStateSpace(StateSpace ss) {
  ContinuousModel model;
  model.poles = SortedEigenvalues(ss.a);
  model.zeros = TransmissionZeros(ss);
  // Leading numerator coefficient: the first non-zero Markov parameter.
  double numerator_gain = ss.d;
  Eigen::VectorXd power_b = ss.b;
  const int relative_degree = static_cast<int>(model.poles.size() - model.zeros.size());
  for (int r = 1; r <= relative_degree && r <= ss.states(); ++r) {
    numerator_gain = (ss.c * power_b)(0);
    power_b = ss.a * power_b;
  }
  model.denominator = PolynomialFromRoots(model.poles);
  model.numerator = PolynomialFromRoots(model.zeros);
  for (double& coefficient : model.numerator) coefficient *= numerator_gain;
  model.state_space = std::move(ss);
  return model;
}

}  // namespace

ContinuousModel ApproximateFractionalPlant(const FractionalTransferFunction& plant_in,
                                           const OraOptions& options) {
  const GroupedPlant grouped = GroupByFractionalPart(ValidatedPlant(plant_in));
  OperatorRealization realization(grouped.lead, options);
  for (const auto& [fractional_part, group] : grouped.groups)
    realization.AddGroup(fractional_part, group);
  return DescribeStateSpace(realization.CloseLoop());
}

std::vector<std::complex<double>> TransmissionZeros(const StateSpace& system) {
  const int n = system.states();
  if (n == 0) return {};
  // Rosenbrock pencil [[A, B], [C, D]] − λ [[I, 0], [0, 0]].
  Eigen::MatrixXd pencil(n + 1, n + 1);
  pencil << system.a, system.b, system.c, system.d;
  Eigen::MatrixXd identity = Eigen::MatrixXd::Zero(n + 1, n + 1);
  identity.topLeftCorner(n, n).setIdentity();
  if (system.d != 0.0) {
    // Biproper: the zeros are the eigenvalues of A − B C / D, better conditioned than QZ.
    return SortedEigenvalues(system.a - system.b * system.c / system.d);
  }
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> solver(pencil, identity, false);
  const double scale = pencil.norm();
  std::vector<std::complex<double>> zeros;
  for (int i = 0; i < n + 1; ++i) {
    const std::complex<double> alpha = solver.alphas()(i);
    const double beta = solver.betas()(i);
    // Infinite generalized eigenvalues come out with β at rounding level.
    if (std::abs(alpha) < 1e10 * std::abs(beta) * std::max(1.0, scale)) {
      zeros.push_back(alpha / beta);
    }
  }
  std::sort(zeros.begin(), zeros.end(), [](auto l, auto r) {
    return std::abs(l) != std::abs(r) ? std::abs(l) < std::abs(r) : l.real() < r.real();
  });
  return zeros;
}

}  // namespace foid
