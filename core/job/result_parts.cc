#include "core/job/result_parts.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/invalid_argument.h"
#include "core/simulation/input_realization.h"

namespace foid {

std::optional<double> FiniteOrNull(double value) {
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

result::Ora OraResult(const OraOptions& ora) {
  result::Ora out;
  out.band = {ora.band_low_rad_s, ora.band_high_rad_s};
  out.pairs = ora.pairs;
  if (ora.method == OraMethod::kRefinedOustaloup)
    out.refinement = result::OraRefinement{"refined", ora.refined_b, ora.refined_d};
  return out;
}

result::OePolynomials OePolynomialsOf(const DiscreteOeModel& model) {
  return {model.b, model.f, model.delay, model.sampling_period_s};
}

result::StateSpace StateSpaceResult(const StateSpace& system) {
  return {system.a, system.b, system.c, system.d};
}

result::Model ModelResult(const PlantModel& model, const std::vector<int>& free) {
  result::Model out;
  out.oe = OePolynomialsOf(model.oe);
  out.theta0 = model.oe.Theta();
  out.free = free;
  result::ModelRealization realization;
  realization.dc_gain = FiniteOrNull(model.discrete.DcGain());
  realization.states = model.continuous.state_space.states();
  realization.continuous = {model.continuous.numerator, model.continuous.denominator,
                            StateSpaceResult(model.continuous.state_space)};
  realization.state_space = StateSpaceResult(model.discrete);
  out.realization = std::move(realization);
  return out;
}

namespace {

StateSpace StateSpaceOf(const result::StateSpace& system, double sampling_period_s,
                        const std::string& field) {
  const Eigen::Index n = system.a.rows();
  Require(system.a.cols() == n, field + ".a", "must be square");
  Require(system.b.rows() == n && system.b.cols() == 1, field + ".b",
          "must be one column of " + std::to_string(n) + " rows (a's size)");
  Require(system.c.rows() == 1 && system.c.cols() == n, field + ".c",
          "must be one row of " + std::to_string(n) + " columns (a's size)");
  StateSpace out;
  out.a = system.a;
  out.b = system.b.col(0);
  out.c = system.c.row(0);
  out.d = system.d;
  out.sampling_period_s = sampling_period_s;
  return out;
}

}  // namespace

PlantModel PlantModelOf(const result::Model& model) {
  Require(model.realization.has_value(), "result.model.continuous",
          "is missing: a structure-only identification has no plant model");
  const result::ModelRealization& realization = *model.realization;
  PlantModel out;
  out.continuous.state_space =
      StateSpaceOf(realization.continuous.state_space, 0.0, "result.model.continuous.state_space");
  out.continuous.numerator = realization.continuous.num;
  out.continuous.denominator = realization.continuous.den;
  out.discrete = StateSpaceOf(realization.state_space, model.oe.ts, "result.model.state_space");
  out.oe = {model.oe.b, model.oe.f, model.oe.nk, model.oe.ts};
  return out;
}

namespace {

std::vector<std::vector<double>> TermsResult(const std::vector<FractionalTerm>& terms) {
  std::vector<std::vector<double>> out;
  for (const FractionalTerm& term : terms) out.push_back({term.coefficient, term.order});
  return out;
}

result::InformationCriteria CriteriaResult(const InformationCriteria& criteria) {
  return {FiniteOrNull(criteria.trace_inverse), FiniteOrNull(criteria.log_det),
          criteria.min_eigenvalue};
}

result::Solver SolverResult(const InputDesign& design) {
  result::Solver out;
  out.name = design.solver;
  out.status = design.status;
  out.iterations = design.iterations;
  out.seconds = design.solver_seconds;
  out.message = design.reason;
  for (const SolverAttempt& attempt : design.attempts) {
    out.attempts.push_back({attempt.name, attempt.variant, attempt.status, attempt.iterations,
                            attempt.seconds, attempt.message});
  }
  out.least_costly_power = design.least_costly_power;
  if (!design.certificate.empty()) out.certificate = design.certificate;
  return out;
}

}  // namespace

result::Setup SetupResult(const JobSpec& spec) {
  result::Setup out;
  out.plant = result::FractionalPlant{TermsResult(spec.plant.numerator), TermsResult(spec.plant.denominator)};
  out.model_ora = OraResult(spec.model_ora);
  out.plant_ora = OraResult(spec.plant_ora);
  out.sampling_time = spec.sampling_period_s;
  out.samples = spec.samples;
  out.noise_variance = spec.noise_variance;
  out.design = result::DesignSetup{spec.design.gamma, spec.design.confidence, spec.design.power_bound,
                                   spec.design.signal_seed};
  return out;
}

result::Estimate EstimateResult(const OeEstimate& estimate) {
  result::Estimate out;
  out.oe = OePolynomialsOf(estimate.model);
  out.theta = estimate.theta;
  out.free = estimate.free;
  out.covariance = estimate.covariance;
  for (Eigen::Index i = 0; i < estimate.covariance.rows(); ++i)
    out.standard_deviation.push_back(std::sqrt(std::max(0.0, estimate.covariance(i, i))));
  out.noise_variance = estimate.noise_variance;
  out.loss = estimate.loss;
  out.fit = estimate.fit_percent;
  out.iterations = estimate.iterations;
  out.status = estimate.status;
  return out;
}

std::optional<result::Application> ApplicationResult(const std::optional<ApplicationCheck>& check) {
  if (!check) return std::nullopt;
  return result::Application{{check->satisfied, check->margin, check->power_needed},
                             check->lmi_min_eigenvalue};
}

result::Signal SignalResult(const RealizedSignal& signal, const std::optional<SignalCost>& cost) {
  result::Signal out;
  out.type = signal.family;
  out.u = PlayedSignal(signal);
  out.offset = signal.offset;
  out.amplitude_bound = signal.amplitude_bound;
  out.scale = signal.scale;
  out.sample_power = signal.sample_power;
  out.peak = signal.peak;
  out.max_instantaneous_power = signal.peak * signal.peak;
  out.crest_factor = signal.crest_factor;
  if (signal.family != SignalFamily::kGaussian) {
    out.periodic = result::PeriodicSignal{static_cast<std::int64_t>(signal.period),
                                          static_cast<std::int64_t>(signal.lead_in),
                                          signal.periods,
                                          signal.schroeder_crest_factor,
                                          signal.iterations,
                                          signal.spectral_mismatch};
  } else {
    out.gaussian = result::GaussianSignal{signal.seed, signal.filter};
  }
  if (cost) {
    out.cost = result::SignalCost{{cost->fim, cost->kept.fraction, CriteriaResult(cost->kept.designed),
                                   CriteriaResult(cost->kept.realized)},
                                  ApplicationResult(cost->application)};
  }
  return out;
}

DesignResult DesignResultOf(const InputDesign& design, DesignObjective objective) {
  DesignResult out;
  const bool solved = !design.c.empty();
  out.spectrum = {design.c, design.power, solved ? SpectrumMaximum(design.c) : 0.0};
  out.fim = design.fim;
  out.covariance_bound = design.covariance_bound;
  out.objective = {objective, FiniteOrNull(design.objective_value)};
  out.application = ApplicationResult(design.application);
  out.condition_number = FiniteOrNull(design.whitened_condition_number);
  out.solver = SolverResult(design);
  return out;
}

}  // namespace foid
