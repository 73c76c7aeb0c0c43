#include "core/job/identify_jobs.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/identification/fractional_order_fit.h"
#include "core/identification/oe_initialization.h"
#include "core/job/json_matrix.h"

namespace foid {
namespace {

using nlohmann::json;

constexpr FractionalParameter kFractionalParameters[] = {
    FractionalParameter::kGain, FractionalParameter::kTimeConstant, FractionalParameter::kAlpha};

json ParametersJson(const FractionalInertialParameters& parameters) {
  json out = json::object();
  for (FractionalParameter parameter : kFractionalParameters)
    out[ToString(parameter)] = parameters.Get(parameter);
  return out;
}

json InitialModelJson(const DiscreteOeModel& model, double loss) {
  json out = OeModelJson(model);
  out["loss"] = loss;
  return out;
}

}  // namespace

json OeModelJson(const DiscreteOeModel& model) {
  return {{"b", model.b}, {"f", model.f}, {"nk", model.delay}, {"ts", model.sampling_period_s}};
}

json OraJson(const OraOptions& ora) {
  json out = {{"band", {ora.band_low_rad_s, ora.band_high_rad_s}}, {"pairs", ora.pairs}};
  if (ora.method == OraMethod::kRefinedOustaloup)
    out.update({{"method", "refined"}, {"refined_b", ora.refined_b}, {"refined_d", ora.refined_d}});
  return out;
}

json OeEstimateJson(const OeEstimate& estimate) {
  std::vector<double> deviations;
  for (Eigen::Index i = 0; i < estimate.covariance.rows(); ++i)
    deviations.push_back(std::sqrt(std::max(0.0, estimate.covariance(i, i))));
  json out = OeModelJson(estimate.model);
  out.update({{"theta", estimate.theta},
              {"free", estimate.free},
              {"covariance", MatrixJson(estimate.covariance)},
              {"standard_deviation", deviations},
              {"noise_variance", estimate.noise_variance},
              {"loss", estimate.loss},
              {"fit", estimate.fit_percent},
              {"iterations", estimate.iterations},
              {"status", ToString(estimate.status)}});
  return out;
}

json RunStructureIdentify(const JobSpec& spec) {
  const OeStructure& structure = *spec.structure;
  const OeStructureEstimate fit = IdentifyOutputErrorFromData(
      spec.data_u, spec.data_y, structure, spec.sampling_period_s, spec.identification);
  const OeInitialization& start = fit.initialization;
  json model = OeModelJson(start.instrumental);
  model["theta0"] = start.instrumental.Theta();
  model["free"] = fit.estimate.free;
  model["structure"] = {{"nb", structure.nb}, {"nf", structure.nf}, {"nk", structure.nk}};
  json estimate = OeEstimateJson(fit.estimate);
  estimate["initialization"] = {
      {"method", structure.nf > 0 ? "arx+sriv" : "least-squares"},
      {"arx", InitialModelJson(start.arx, start.arx_loss)},
      {"instrumental", InitialModelJson(start.instrumental, start.instrumental_loss)},
      {"instrumental_iterations", start.instrumental_iterations},
      {"stabilized", start.stabilized}};
  return {{"kind", "identify"},
          {"status", "done"},
          {"error", nullptr},
          {"result",
           {{"model", model},
            {"estimate", estimate},
            {"setup", {{"sampling_time", spec.sampling_period_s}, {"samples", spec.samples}}}}}};
}

json FractionalEstimateJson(const JobSpec& spec) {
  // The inertial form's terms (RequireIdentifySectionsFit): gain s⁰ / (T s^α + 1 s⁰).
  FractionalInertialParameters start{spec.plant.numerator.front().coefficient, 1.0, *spec.alpha};
  for (const FractionalTerm& term : spec.plant.denominator) {
    if (term.order > 0.0) start.time_constant_s = term.coefficient;
  }
  const FractionalFit fit = FitFractionalInertialPlant(spec.data_u, spec.data_y, start,
                                                       spec.fractional_estimate, spec.model_ora,
                                                       spec.sampling_period_s);
  const FractionalOraBias bias =
      EstimateOraBias(spec.data_u, fit, spec.model_ora, spec.sampling_period_s);
  json estimated = json::array();
  for (FractionalParameter parameter : fit.estimated) estimated.push_back(ToString(parameter));
  json out = ParametersJson(fit.parameters);
  json ora_bias = ParametersJson(bias.bias);
  ora_bias["reference_ora"] = OraJson(bias.reference);
  // At an integer α the ORA model is exact s^α whatever its pairs, so the refit cannot see
  // what the ORA would do to a fractional truth: the bias estimate is then blind.
  ora_bias["at_integer_order"] = std::abs(fit.parameters.alpha - std::round(fit.parameters.alpha)) < 1e-3;
  out.update({{"standard_deviation", ParametersJson(fit.standard_deviation)},
              {"estimated", estimated},
              {"covariance", MatrixJson(fit.covariance)},
              {"noise_variance", fit.noise_variance},
              {"loss", fit.loss},
              {"iterations", fit.iterations},
              {"status", ToString(fit.status)},
              {"model_ora", OraJson(spec.model_ora)},
              {"ora_bias", ora_bias}});
  return out;
}

}  // namespace foid
