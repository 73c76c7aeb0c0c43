#include "core/job/identify_jobs.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/identification/fractional_order_fit.h"
#include "core/identification/oe_initialization.h"
#include "core/job/result_parts.h"

namespace foid {
namespace {

result::FractionalParameters ParametersResult(const FractionalInertialParameters& parameters) {
  return {parameters.Get(FractionalParameter::kGain), parameters.Get(FractionalParameter::kTimeConstant),
          parameters.Get(FractionalParameter::kAlpha)};
}

result::InitialModel InitialModelResult(const DiscreteOeModel& model, double loss) {
  return {OePolynomialsOf(model), loss};
}

}  // namespace

JobResult RunStructureIdentify(const JobSpec& spec) {
  const OeStructure& structure = *spec.structure;
  const OeStructureEstimate fit = IdentifyOutputErrorFromData(
      spec.data_u, spec.data_y, structure, spec.sampling_period_s, spec.identification);
  const OeInitialization& start = fit.initialization;
  IdentifyResult result;
  result.model.oe = OePolynomialsOf(start.instrumental);
  result.model.theta0 = start.instrumental.Theta();
  result.model.free = fit.estimate.free;
  result.model.structure = result::OeStructure{structure.nb, structure.nf, structure.nk};
  result.estimate = EstimateResult(fit.estimate);
  result.estimate.initialization = result::Initialization{
      structure.nf > 0 ? "arx+sriv" : "least-squares", InitialModelResult(start.arx, start.arx_loss),
      InitialModelResult(start.instrumental, start.instrumental_loss), start.instrumental_iterations,
      start.stabilized};
  result.setup.sampling_time = spec.sampling_period_s;
  result.setup.samples = spec.samples;
  return FinishedJob(JobKind::kIdentify, std::nullopt, std::move(result));
}

result::FractionalEstimate FractionalEstimateResult(const JobSpec& spec) {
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
  result::FractionalEstimate out;
  out.parameters = ParametersResult(fit.parameters);
  out.standard_deviation = ParametersResult(fit.standard_deviation);
  out.estimated = fit.estimated;
  out.covariance = fit.covariance;
  out.noise_variance = fit.noise_variance;
  out.loss = fit.loss;
  out.iterations = fit.iterations;
  out.status = fit.status;
  out.model_ora = OraResult(spec.model_ora);
  out.ora_bias.bias = ParametersResult(bias.bias);
  out.ora_bias.reference_ora = OraResult(bias.reference);
  // At an integer α the ORA model is exact s^α whatever its pairs, so the refit cannot see
  // what the ORA would do to a fractional truth: the bias estimate is then blind.
  out.ora_bias.at_integer_order = std::abs(fit.parameters.alpha - std::round(fit.parameters.alpha)) < 1e-3;
  return out;
}

}  // namespace foid
