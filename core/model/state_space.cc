#include "core/model/state_space.h"

#include <cstdlib>

#include "core/invalid_argument.h"
#include "core/invariant.h"

namespace foid {
namespace {

using Complex = std::complex<double>;

void RequireSameTimebase(const StateSpace& left, const StateSpace& right) {
  // Connecting systems of different timebases is a programming error, not user input.
  FOID_INVARIANT(left.sampling_period_s == right.sampling_period_s);
}

}  // namespace

Complex StateSpace::Evaluate(Complex point) const {
  if (states() == 0) return d;
  const Eigen::MatrixXcd resolvent =
      point * Eigen::MatrixXcd::Identity(states(), states()) - a.cast<Complex>();
  const Eigen::VectorXcd x = resolvent.partialPivLu().solve(b.cast<Complex>());
  return (c.cast<Complex>() * x)(0) + d;
}

Complex StateSpace::FrequencyResponse(double frequency_rad_s) const {
  const Complex j(0.0, 1.0);
  if (is_discrete()) return Evaluate(std::exp(j * frequency_rad_s * sampling_period_s));
  return Evaluate(j * frequency_rad_s);
}

double StateSpace::DcGain() const { return Evaluate(is_discrete() ? 1.0 : 0.0).real(); }

StateSpace StaticGain(double gain) {
  StateSpace system;
  system.a.resize(0, 0);
  system.b.resize(0);
  system.c.resize(0);
  system.d = gain;
  return system;
}

StateSpace Series(const StateSpace& first, const StateSpace& second) {
  RequireSameTimebase(first, second);
  const int n1 = first.states();
  const int n2 = second.states();
  StateSpace out;
  out.sampling_period_s = first.sampling_period_s;
  out.a = Eigen::MatrixXd::Zero(n1 + n2, n1 + n2);
  out.a.topLeftCorner(n1, n1) = first.a;
  out.a.bottomLeftCorner(n2, n1) = second.b * first.c;
  out.a.bottomRightCorner(n2, n2) = second.a;
  out.b.resize(n1 + n2);
  out.b << first.b, second.b * first.d;
  out.c.resize(n1 + n2);
  out.c << second.d * first.c, second.c;
  out.d = second.d * first.d;
  return out;
}

StateSpace Scaled(const StateSpace& system, double gain) {
  StateSpace out = system;
  out.c *= gain;
  out.d *= gain;
  return out;
}

StateSpace Inverse(const StateSpace& system) {
  Require(system.d != 0.0, "model", "a strictly proper system has no proper inverse");
  StateSpace out;
  out.sampling_period_s = system.sampling_period_s;
  out.a = system.a - system.b * system.c / system.d;
  out.b = system.b / system.d;
  out.c = -system.c / system.d;
  out.d = 1.0 / system.d;
  return out;
}

}  // namespace foid
