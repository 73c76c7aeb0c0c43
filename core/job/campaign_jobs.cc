#include "core/job/campaign_jobs.h"

#include <optional>
#include <string>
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
#include "core/simulation/signal_family.h"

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

// What a round measured: its samples appended to the record, or why there are none.
struct Measurement {
  enum class Outcome { kMeasured, kAwaitingData, kFailed } outcome = Outcome::kMeasured;
  std::optional<JobError> error;  ///< kFailed only.
};

// The record of every sample so far: the inputs played (deviation from the offset) and the
// outputs measured or simulated for them.
struct CampaignRecord {
  std::vector<double> u;
  std::vector<double> y;
};

// How a round's signal meets the plant. Simulated: the true plant (plant, plant_ora) from rest
// on the whole record with campaign.seed's noise, so earlier samples never change. On a rig:
// the next samples of spec.data, as the rig measured them when it played the signal.
Measurement Measure(const JobSpec& spec, const PlantModel* plant, const SignalDesign& designed,
                    int round, CampaignRecord& record) {
  const std::vector<double>& played = designed.signal.deviation;
  const std::string at_round = "round " + std::to_string(round) + ": ";
  if (spec.campaign.on_rig) {
    const std::size_t first = record.u.size();
    if (first == spec.data_u.size()) return {Measurement::Outcome::kAwaitingData, std::nullopt};
    if (spec.data_u.size() - first < played.size()) {
      return {Measurement::Outcome::kFailed,
              JobError{"data.u", at_round + "its signal has " + std::to_string(played.size()) +
                                     " samples, the data only " +
                                     std::to_string(spec.data_u.size() - first) +
                                     " after the " + std::to_string(first) +
                                     " of the rounds before"}};
    }
    // The rig played u0 + v and the data hold u as measured: the record keeps u − u0, as
    // the simulated campaign keeps v.
    const double offset = designed.signal.offset;
    for (std::size_t t = first; t < first + played.size(); ++t) {
      record.u.push_back(spec.data_u[t] - offset);
      record.y.push_back(spec.data_y[t]);
    }
    return {};
  }
  record.u.insert(record.u.end(), played.begin(), played.end());
  SampledSimulation simulation =
      SimulateSampled(plant->continuous.state_space, record.u, spec.sampling_period_s,
                      spec.noise_variance, spec.campaign.seed, spec.simulation);
  if (!simulation.diagnostics.succeeded)
    return {Measurement::Outcome::kFailed,
            JobError{"simulation", at_round + simulation.diagnostics.message}};
  record.y = std::move(simulation.output);
  return {};
}

}  // namespace

JobResult RunCampaignJob(const JobSpec& spec) {
  std::optional<PlantModel> plant;
  if (!spec.campaign.on_rig)
    plant = BuildPlantModel(spec.plant, spec.plant_ora, spec.sampling_period_s);
  CampaignResult result;
  CampaignRecord record;
  FractionalInertialParameters estimate = spec.campaign.guess;
  std::optional<JobError> error;
  bool awaiting_data = false;
  for (int round = 1; round <= spec.campaign.rounds; ++round) {
    const PlantModel model = ModelAt(spec, estimate);
    const std::vector<int> free = ResolveFreeParameters(spec, model.oe);
    SignalDesign designed;
    try {
      designed = DesignSpecSignal(RoundDesignSpec(spec, estimate, model, free, record.u, round),
                                  model, free);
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
    const Measurement measured = Measure(spec, plant ? &*plant : nullptr, designed, round, record);
    if (measured.outcome == Measurement::Outcome::kAwaitingData) {
      result.next = result::CampaignNextRound{round, Reported(estimate),
                                              designed.designed.design.power,
                                              SignalResult(designed.signal, std::nullopt)};
      awaiting_data = true;
      break;
    }
    if (measured.outcome == Measurement::Outcome::kFailed) {
      error = measured.error;
      break;
    }
    result::CampaignRound row;
    row.round = round;
    row.design_point = Reported(estimate);
    row.design_power = designed.designed.design.power;
    row.sample_power = designed.signal.sample_power;
    row.samples = static_cast<std::int64_t>(designed.signal.deviation.size());

    const std::vector<FractionalParameter> all(std::begin(kAllFractional), std::end(kAllFractional));
    const FractionalFit fit = FitFractionalInertialPlant(record.u, record.y, estimate, all,
                                                         spec.model_ora, spec.sampling_period_s);
    estimate = fit.parameters;
    row.estimate = Reported(fit.parameters);
    row.standard_deviation = Reported(fit.standard_deviation);
    row.fit_status = fit.status;

    const PlantModel fitted = ModelAt(spec, estimate);
    const std::vector<int> fitted_free = ResolveFreeParameters(spec, fitted.oe);
    const OeEstimate oe = IdentifyOutputError(record.u, record.y, fitted.oe, fitted_free,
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
    const auto samples = static_cast<long>(record.u.size());
    const Eigen::MatrixXd per_sample =
        RealizedFisherInformation(fitted.oe, fitted_free, spec.noise_variance, record.u);
    row.information = static_cast<double>(samples) * per_sample;
    const ApplicationRequirement requirement{
        spec.design.gamma, spec.design.confidence,
        ApplicationHessian(fitted.oe, fitted_free, CampaignCriterion(spec))};
    const ApplicationCheck check =
        CheckApplicationInformation(per_sample, MeanSquare(record.u), samples, requirement);
    row.application = {check.satisfied, check.margin, check.power_needed};
    result.totals.energy += row.sample_power * static_cast<double>(row.samples);
    result.rounds.push_back(std::move(row));
    if (check.satisfied && spec.campaign.stop == CampaignStop::kRequirement) break;
  }
  // Data beyond the rounds the campaign played would be silently ignored.
  if (!error && !awaiting_data && spec.campaign.on_rig && record.u.size() < spec.data_u.size()) {
    error = JobError{"data.u", "holds " + std::to_string(spec.data_u.size() - record.u.size()) +
                                   " samples after the campaign ended (round " +
                                   std::to_string(result.rounds.size()) + ", " +
                                   std::to_string(record.u.size()) + " samples)"};
  }
  result::CampaignTotals& totals = result.totals;
  totals.rounds = static_cast<int>(result.rounds.size());
  totals.samples = static_cast<std::int64_t>(record.u.size());
  totals.mean_power = totals.samples > 0 ? totals.energy / static_cast<double>(totals.samples) : 0.0;
  totals.satisfied = !result.rounds.empty() && result.rounds.back().application.satisfied;
  totals.stopped = error           ? "failed"
                   : awaiting_data ? "awaiting data"
                   : totals.satisfied && spec.campaign.stop == CampaignStop::kRequirement
                       ? "requirement met"
                       : "rounds exhausted";
  return FinishedJob(JobKind::kCampaign, std::move(error), std::move(result));
}

}  // namespace foid
