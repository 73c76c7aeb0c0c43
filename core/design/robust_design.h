#pragma once

#include <optional>
#include <vector>

#include "core/design/input_design.h"

namespace foid {

/// A robust design beside its nominal twin (docs/reproduction.md, "robust design over α").
struct RobustDesign {
  /// The design with every scenario's application LMI (problem.scenarios) besides the
  /// nominal one; its scenario_checks hold each scenario's margin.
  InputDesign robust;
  /// The same problem without the scenarios: what the paper's method designs.
  InputDesign nominal;
  /// CheckApplication of the nominal design's c on each scenario (empty when the nominal
  /// design has no spectrum): how far a design for one α misses the others.
  std::vector<ApplicationCheck> nominal_checks;
  /// robust.power / nominal.power, when both designs have a spectrum. For the min-power
  /// objective, the price of robustness in input power (≥ 1 up to the solvers' accuracy:
  /// the robust set is a subset of the nominal one); for A/D/E at a bound both designs
  /// usually spend the bound (≈ 1) and the price shows in the objective values instead.
  std::optional<double> price_of_robustness;
};

/// Solves `problem` (which must have scenarios and an application requirement) and the same
/// problem without its scenarios, each by DesignInput with `options` (the recovery ladder
/// and certification apply to both), and compares them. Throws as DesignInput does.
RobustDesign DesignRobustInput(const FisherInformationBasis& basis,
                               const InputDesignProblem& problem,
                               const DesignSolverOptions& options = {});

}  // namespace foid
