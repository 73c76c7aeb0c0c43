// The "design.robust" section of a job spec (docs/reproduction.md, "robust design over α"),
// in its own file so that the design section only calls it.
#include "core/job/robust_section.h"

#include <cmath>
#include <string>

#include "core/invalid_argument.h"

namespace foid {
namespace {

// (0, 2): the orders the ORA of model_ora approximates (one fractional part, below a double
// integrator); an integer α (1) is the rational plant itself.
void RequireOrder(double alpha, const std::string& field) {
  Require(alpha > 0.0 && alpha < 2.0, field,
          "must be a fractional order in (0, 2) (got " + FormatValue(alpha) + ")");
}

}  // namespace

std::vector<double> RobustAlphas(const RobustSpec& robust) {
  if (!robust.interval) return robust.alpha;
  const auto [low, high] = *robust.interval;
  std::vector<double> alphas;
  for (long long i = 0; i < robust.scenarios; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(robust.scenarios - 1);
    // Rounded to 12 decimals: 0.85 + 0.1·½ is 0.8999999999999999 in binary, and a user who
    // asks for [0.85, 0.95] in 3 steps means 0.9 (an interval narrower than 1e-12 merely
    // repeats a scenario, which adds a redundant LMI and changes no design).
    alphas.push_back(std::round((low + (high - low) * t) * 1e12) / 1e12);
  }
  return alphas;
}

void ReadRobustSection(JsonObjectReader robust, JobSpec& spec) {
  robust.RejectUnknownFields({"alpha", "alpha_interval", "scenarios"});
  Require(spec.alpha.has_value(), "design.robust",
          "needs the plant in the inertial form k/(T s^alpha + 1) (plant.gain, "
          "plant.time_constant, plant.alpha): the scenarios replace its alpha");
  const DesignSpec& design = spec.design;
  Require(design.has_application && design.constrain_application, "design.robust",
          "needs design.application with mode \"constrain\": the scenarios extend its set");
  Require(design.criterion != DesignCriterion::kHessian, "design.robust",
          "needs a computed application criterion (\"relative-frequency-error\" or "
          "\"frequency-error\"): a given Hessian belongs to the nominal model alone");
  const bool listed = robust.Has("alpha");
  Require(listed != robust.Has("alpha_interval"), "design.robust",
          "give either alpha (a list of orders) or alpha_interval with scenarios");
  RobustSpec out;
  if (listed) {
    Require(!robust.Has("scenarios"), "design.robust.scenarios",
            "is for alpha_interval (a listed alpha gives its scenarios itself)");
    out.alpha = robust.NumberArray("alpha");
    Require(!out.alpha.empty(), "design.robust.alpha", "must list at least one order");
    for (std::size_t i = 0; i < out.alpha.size(); ++i)
      RequireOrder(out.alpha[i], "design.robust.alpha[" + std::to_string(i) + "]");
  } else {
    const std::vector<double> interval = robust.NumberArray("alpha_interval");
    Require(interval.size() == 2, "design.robust.alpha_interval", "must be [low, high]");
    RequireOrder(interval[0], "design.robust.alpha_interval[0]");
    RequireOrder(interval[1], "design.robust.alpha_interval[1]");
    Require(interval[0] < interval[1], "design.robust.alpha_interval",
            "must have low < high (got [" + FormatValue(interval[0]) + ", " +
                FormatValue(interval[1]) + "])");
    out.interval.emplace(interval[0], interval[1]);
    out.scenarios = robust.Integer("scenarios");
    Require(out.scenarios >= 2, "design.robust.scenarios",
            "must be a whole number >= 2 (the interval's ends are scenarios; got " +
                std::to_string(out.scenarios) + ")");
  }
  robust.Finish();
  spec.design.robust = std::move(out);
}

FractionalTransferFunction ScenarioPlant(const JobSpec& spec, double alpha) {
  Require(spec.alpha.has_value(), "design.robust", "needs the plant in the inertial form");
  FractionalTransferFunction plant = spec.plant;
  for (auto* side : {&plant.numerator, &plant.denominator}) {
    for (FractionalTerm& term : *side) {
      if (term.order == *spec.alpha) term.order = alpha;
    }
  }
  return ValidatedPlant(plant);
}

}  // namespace foid
