#include "core/job/robust_jobs.h"

#include "core/job/robust_section.h"

namespace foid {
namespace {

result::ApplicationCheck CheckResult(const ApplicationCheck& check) {
  return {check.satisfied, check.margin, check.power_needed};
}

std::optional<double> IfSolved(bool solved, double value) {
  if (!solved) return std::nullopt;
  return value;
}

}  // namespace

std::vector<ScenarioRequirement> RobustScenarios(const JobSpec& spec,
                                                 ApplicationCriterion criterion) {
  std::vector<ScenarioRequirement> scenarios;
  for (double alpha : RobustAlphas(*spec.design.robust)) {
    const PlantModel model =
        BuildPlantModel(ScenarioPlant(spec, alpha), spec.model_ora, spec.sampling_period_s);
    const std::vector<int> free = ResolveFreeParameters(spec, model.oe);
    ScenarioRequirement scenario;
    scenario.basis = ComputeFisherInformationBasis(model.oe, free, spec.noise_variance,
                                                   spec.design.fir_length);
    scenario.hessian = ApplicationHessian(model.oe, free, criterion);
    scenarios.push_back(std::move(scenario));
  }
  return scenarios;
}

result::Robust RobustResult(const JobSpec& spec, const RobustDesign& design) {
  const std::vector<double> alphas = RobustAlphas(*spec.design.robust);
  result::Robust out;
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    result::RobustScenario row;
    row.alpha = alphas[i];
    if (i < design.robust.scenario_checks.size()) row.robust = CheckResult(design.robust.scenario_checks[i]);
    if (i < design.nominal_checks.size()) row.nominal = CheckResult(design.nominal_checks[i]);
    out.scenarios.push_back(std::move(row));
  }
  const bool robust_solved = !design.robust.c.empty();
  const bool nominal_solved = !design.nominal.c.empty();
  out.nominal_power = IfSolved(nominal_solved, design.nominal.power);
  out.robust_power = IfSolved(robust_solved, design.robust.power);
  out.price_of_robustness = design.price_of_robustness;
  out.objective = {spec.design.objective, IfSolved(nominal_solved, design.nominal.objective_value),
                   IfSolved(robust_solved, design.robust.objective_value)};
  out.nominal_status = design.nominal.status;
  return out;
}

}  // namespace foid
