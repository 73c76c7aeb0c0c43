#include "core/job/robust_jobs.h"

#include "core/job/robust_section.h"

namespace foid {
namespace {

using nlohmann::json;

json CheckJson(const ApplicationCheck& check) {
  return {{"satisfied", check.satisfied},
          {"margin", check.margin},
          {"power_needed", check.power_needed}};
}

json OptionalNumber(bool present, double value) { return present ? json(value) : json(nullptr); }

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

json RobustJson(const JobSpec& spec, const RobustDesign& design) {
  const std::vector<double> alphas = RobustAlphas(*spec.design.robust);
  json scenarios = json::array();
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    json row = {{"alpha", alphas[i]}};
    if (i < design.robust.scenario_checks.size())
      row.update(CheckJson(design.robust.scenario_checks[i]));
    row["nominal"] =
        i < design.nominal_checks.size() ? CheckJson(design.nominal_checks[i]) : json(nullptr);
    scenarios.push_back(std::move(row));
  }
  const bool robust_solved = !design.robust.c.empty();
  const bool nominal_solved = !design.nominal.c.empty();
  return {{"scenarios", std::move(scenarios)},
          {"nominal_power", OptionalNumber(nominal_solved, design.nominal.power)},
          {"robust_power", OptionalNumber(robust_solved, design.robust.power)},
          {"price_of_robustness",
           OptionalNumber(design.price_of_robustness.has_value(),
                          design.price_of_robustness.value_or(0.0))},
          {"objective",
           {{"name", ToString(spec.design.objective)},
            {"nominal", OptionalNumber(nominal_solved, design.nominal.objective_value)},
            {"robust", OptionalNumber(robust_solved, design.robust.objective_value)}}},
          {"nominal_status", ToString(design.nominal.status)}};
}

}  // namespace foid
