#include "core/design/robust_design.h"

#include <utility>

#include "core/invalid_argument.h"

namespace foid {

RobustDesign DesignRobustInput(const FisherInformationBasis& basis,
                               const InputDesignProblem& problem,
                               const DesignSolverOptions& options) {
  Require(!problem.scenarios.empty(), "design.robust", "needs at least one scenario");
  RobustDesign result;
  result.robust = DesignInput(basis, problem, options);
  InputDesignProblem nominal = problem;
  nominal.scenarios.clear();
  result.nominal = DesignInput(basis, nominal, options);
  if (!result.nominal.c.empty()) {
    for (const ScenarioRequirement& scenario : problem.scenarios) {
      result.nominal_checks.push_back(
          CheckApplication(scenario.basis, result.nominal.c, problem.samples,
                           ScenarioApplication(*problem.application, scenario)));
    }
  }
  if (!result.robust.c.empty() && !result.nominal.c.empty() && result.nominal.power > 0.0)
    result.price_of_robustness = result.robust.power / result.nominal.power;
  return result;
}

}  // namespace foid
