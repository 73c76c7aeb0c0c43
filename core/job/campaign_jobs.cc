#include "core/job/campaign_jobs.h"

#include <utility>
#include <vector>

#include "core/design/fisher_information.h"
#include "core/design/realized_information.h"
#include "core/invalid_argument.h"
#include "core/identification/fractional_order_fit.h"
#include "core/identification/oe_identification.h"
#include "core/job/design_jobs.h"
#include "core/job/job_runner.h"
#include "core/job/result_parts.h"
#include "core/model/fractional_plant.h"
#include "core/simulation/sampled_simulation.h"

namespace foid {
namespace {

constexpr FractionalParameter kAllFractional[] = {
    FractionalParameter::kGain, FractionalParameter::kTimeConstant, FractionalParameter::kAlpha};

result::FractionalParameters Reported(const FractionalInertialParameters& p) {
  return {p.gain, p.time_constant_s, p.alpha};
}

PlantModel ModelAt(const JobSpec& spec, const FractionalInertialParameters& p) {
  return BuildPlantModel(FractionalInertialPlant(p.gain, p.time_constant_s, p.alpha),
                         spec.model_ora, spec.sampling_period_s);
}

// The spec of round r's design: the campaign's design section at the estimate, for N samples
// per round, on top of what the record so far tells about the model's free parameters.
JobSpec RoundDesignSpec(const JobSpec& spec, const FractionalInertialParameters& estimate,
                        const PlantModel& model, const std::vector<int>& free,
                        const std::vector<double>& record, int round) {
  JobSpec design = spec;
  design.kind = JobKind::kDesign;
  design.plant = FractionalInertialPlant(estimate.gain, estimate.time_constant_s, estimate.alpha);
  design.alpha = estimate.alpha;
  design.samples = spec.campaign.samples_per_round;
  // A new realization each round: the same seed would replay the same noise filter input.
  design.design.signal.seed = spec.design.signal.seed + static_cast<std::uint64_t>(round - 1);
  design.design.signal_seed = design.design.signal.seed;
  if (!record.empty()) {
    design.design.prior_information = PriorInformationSpec{
        RealizedFisherInformation(model.oe, free, spec.noise_variance, record),
        static_cast<std::int64_t>(record.size())};
  }
  return design;
}

ApplicationCriterion CampaignCriterion(const JobSpec& spec) {
  return spec.design.criterion == DesignCriterion::kFrequencyError
             ? ApplicationCriterion::kFrequencyError
             : ApplicationCriterion::kRelativeFrequencyError;
}

// Mean square of the record, for power_needed (what the record as a whole cost per sample).
double MeanSquare(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

}  // namespace

JobResult RunCampaignJob(const JobSpec& spec) {
  const PlantModel plant = BuildPlantModel(spec.plant, spec.plant_ora, spec.sampling_period_s);
  CampaignResult result;
  std::vector<double> record;
  FractionalInertialParameters estimate = spec.campaign.guess;
  std::optional<JobError> error;
  for (int round = 1; round <= spec.campaign.rounds; ++round) {
    const PlantModel model = ModelAt(spec, estimate);
    const std::vector<int> free = ResolveFreeParameters(spec, model.oe);
    SignalDesign designed;
    try {
      designed = DesignSpecSignal(RoundDesignSpec(spec, estimate, model, free, record, round), model, free);
    } catch (const InvalidArgument& refused) {
      // The spec was valid; the model at this estimate is not one a design can use (seen:
      // a fit at α within 10⁻⁵ of 1, whose ORA pair nearly cancels and leaves M(c) singular).
      designed.designed.error = JobError{refused.field(), refused.rule()};
    }
    if (designed.designed.error) {
      error = designed.designed.error;
      error->rule = "round " + std::to_string(round) + ": " + error->rule;
      break;
    }
    const std::vector<double>& played = designed.signal.deviation;
    record.insert(record.end(), played.begin(), played.end());
    const SampledSimulation simulation =
        SimulateSampled(plant.continuous.state_space, record, spec.sampling_period_s,
                        spec.noise_variance, spec.campaign.seed, spec.simulation);
    if (!simulation.diagnostics.succeeded) {
      error = JobError{"simulation", "round " + std::to_string(round) + ": " +
                                         simulation.diagnostics.message};
      break;
    }
    result::CampaignRound row;
    row.round = round;
    row.design_point = Reported(estimate);
    row.design_power = designed.designed.design.power;
    row.sample_power = designed.signal.sample_power;
    row.samples = static_cast<std::int64_t>(played.size());

    const std::vector<FractionalParameter> all(std::begin(kAllFractional), std::end(kAllFractional));
    const FractionalFit fit = FitFractionalInertialPlant(record, simulation.output, estimate, all,
                                                         spec.model_ora, spec.sampling_period_s);
    estimate = fit.parameters;
    row.estimate = Reported(fit.parameters);
    row.standard_deviation = Reported(fit.standard_deviation);
    row.fit_status = fit.status;

    const PlantModel fitted = ModelAt(spec, estimate);
    const std::vector<int> fitted_free = ResolveFreeParameters(spec, fitted.oe);
    const OeEstimate oe = IdentifyOutputError(record, simulation.output, fitted.oe, fitted_free,
                                              spec.identification);
    row.oe = OePolynomialsOf(oe.model);
    row.theta = oe.theta;
    row.free = fitted_free;
    for (Eigen::Index i = 0; i < oe.covariance.rows(); ++i)
      row.theta_standard_deviation.push_back(std::sqrt(std::max(oe.covariance(i, i), 0.0)));
    // The check the next round's design would start from: the record's information at the
    // model of the estimate (with λ0, as the design counts it) against V''app there. Were it
    // judged by other numbers (the OE fit's λ̂ and θ̂), a round could fail the check while the
    // next design, seeing the same record as enough, asks for no new information at all.
    const auto samples = static_cast<long>(record.size());
    const Eigen::MatrixXd per_sample =
        RealizedFisherInformation(fitted.oe, fitted_free, spec.noise_variance, record);
    row.information = static_cast<double>(samples) * per_sample;
    const ApplicationRequirement requirement{
        spec.design.gamma, spec.design.confidence,
        ApplicationHessian(fitted.oe, fitted_free, CampaignCriterion(spec))};
    const ApplicationCheck check =
        CheckApplicationInformation(per_sample, MeanSquare(record), samples, requirement);
    row.application = {check.satisfied, check.margin, check.power_needed};
    result.totals.energy += row.sample_power * static_cast<double>(row.samples);
    result.rounds.push_back(std::move(row));
    if (check.satisfied && spec.campaign.stop == CampaignStop::kRequirement) break;
  }
  result::CampaignTotals& totals = result.totals;
  totals.rounds = static_cast<int>(result.rounds.size());
  totals.samples = static_cast<std::int64_t>(record.size());
  totals.mean_power = totals.samples > 0 ? totals.energy / static_cast<double>(totals.samples) : 0.0;
  totals.satisfied = !result.rounds.empty() && result.rounds.back().application.satisfied;
  totals.stopped = error               ? "failed"
                   : totals.satisfied && spec.campaign.stop == CampaignStop::kRequirement
                       ? "requirement met"
                       : "rounds exhausted";
  return FinishedJob(JobKind::kCampaign, std::move(error), std::move(result));
}

}  // namespace foid
