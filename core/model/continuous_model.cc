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

}  // namespace

ContinuousModel ApproximateFractionalPlant(const FractionalTransferFunction& plant_in,
                                           const OraOptions& options) {
  const FractionalTransferFunction plant = ValidatedPlant(plant_in);
  const auto leading = std::max_element(
      plant.denominator.begin(), plant.denominator.end(),
      [](const FractionalTerm& l, const FractionalTerm& r) { return l.order < r.order; });
  const SplitOrder lead = Split(leading->order);
  const double lead_coefficient = leading->coefficient;

  std::map<double, OperatorGroup> groups;  // keyed by fractional part γ
  for (const FractionalTerm& term : plant.denominator) {
    if (&term == &*leading) continue;
    const SplitOrder split = Split(term.order);
    AddTap(groups[split.fractional_part].feedback_taps, lead.integer_part - split.integer_part,
           term.coefficient / lead_coefficient);
  }
  for (const FractionalTerm& term : plant.numerator) {
    const SplitOrder split = Split(term.order);
    AddTap(groups[split.fractional_part].output_taps, lead.integer_part - split.integer_part,
           term.coefficient / lead_coefficient);
  }

  // Structure (why: fewest states without expanding polynomials): one chain of
  // integrators on w, tapped at every depth the leading fractional part needs, and at the
  // first depth of each other group; that group applies R_γ·R_{γ_L}⁻¹ there (R_{γ_L}⁻¹ is
  // shared by the groups that start at the same depth) followed by its own tapped chain.
  OpenLoopBuilder loop;
  std::vector<Signal> shared_chain{loop.LoopInput()};
  auto shared_tap = [&](int depth) {
    while (static_cast<int>(shared_chain.size()) <= depth)
      shared_chain.push_back(loop.Append(IntegratorChain(1), shared_chain.back()));
    return shared_chain[depth];
  };
  std::map<int, Signal> inverse_leading;  // R_{γ_L}⁻¹ applied at a shared depth
  auto inverse_leading_at = [&](int depth) {
    if (lead.fractional_part == 0.0) return shared_tap(depth);
    auto found = inverse_leading.find(depth);
    if (found != inverse_leading.end()) return found->second;
    const Signal tap = shared_tap(depth);
    const Signal out =
        loop.Append(Inverse(FractionalPowerApproximation(lead.fractional_part, options)), tap);
    inverse_leading.emplace(depth, out);
    return out;
  };
  Signal feedback{Eigen::RowVectorXd::Zero(0), 0.0};
  Signal output{Eigen::RowVectorXd::Zero(0), 0.0};
  auto accumulate_taps = [&](const OperatorGroup& group, int depth, const Signal& tap) {
    if (depth < static_cast<int>(group.feedback_taps.size()))
      loop.Accumulate(feedback, tap, group.feedback_taps[depth]);
    if (depth < static_cast<int>(group.output_taps.size()))
      loop.Accumulate(output, tap, group.output_taps[depth]);
  };

  for (const auto& [fractional_part, group] : groups) {
    const int last = static_cast<int>(std::max(group.feedback_taps.size(),
                                               group.output_taps.size())) - 1;
    auto has_tap = [&](int m) {
      return (m < static_cast<int>(group.feedback_taps.size()) && group.feedback_taps[m] != 0.0) ||
             (m < static_cast<int>(group.output_taps.size()) && group.output_taps[m] != 0.0);
    };
    int first = 0;
    while (first < last && !has_tap(first)) ++first;
    if (fractional_part == lead.fractional_part) {
      for (int m = first; m <= last; ++m) {
        if (has_tap(m)) accumulate_taps(group, m, shared_tap(m));
      }
      continue;
    }
    Signal tap = inverse_leading_at(first);
    if (fractional_part > 0.0) tap = loop.Append(FractionalPowerApproximation(fractional_part, options), tap);
    for (int m = first; m <= last; ++m) {
      if (m > first) tap = loop.Append(IntegratorChain(1), tap);
      accumulate_taps(group, m, tap);
    }
  }
  feedback = loop.Padded(feedback);
  output = loop.Padded(output);

  // Close w = u − feedback:  w = (u − C_f x)/(1 + D_f).
  const double denominator = 1.0 + feedback.d;
  Require(std::abs(denominator) > 1e-12, "plant.den",
          "the approximated transfer function is ill-posed (1 + D(∞) = 0)");
  ContinuousModel model;
  StateSpace& ss = model.state_space;
  ss.a = loop.a() - loop.b() * feedback.c / denominator;
  ss.b = loop.b() / denominator;
  ss.c = output.c - output.d * feedback.c / denominator;
  ss.d = output.d / denominator;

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
  return model;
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
