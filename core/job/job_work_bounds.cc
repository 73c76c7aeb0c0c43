#include "core/job/job_work_bounds.h"

#include <cmath>
#include <set>

#include "core/design/ora_advisor.h"
#include "core/invalid_argument.h"
#include "core/job/robust_section.h"

namespace foid {
namespace {

void RequireModelStates(const FractionalTransferFunction& plant, int pairs,
                        const std::string& field) {
  const int states = ModelStatesBound(plant, pairs);
  Require(states <= kMaximumModelStates, field,
          "the model would have up to " + std::to_string(states) + " states (highest order + " +
              "2 × pairs per fractional order of the plant); at most " +
              std::to_string(kMaximumModelStates) + " are allowed, so use fewer pairs");
}

// A robust design builds one model per scenario: at most kMaximumRobustScenarios, each
// within the model-size bound (its α may have another integer part than the nominal's).
void RequireBoundedRobustDesign(const JobSpec& spec) {
  if (!spec.design.robust) return;
  const RobustSpec& robust = *spec.design.robust;
  const long long count =
      robust.interval ? robust.scenarios : static_cast<long long>(robust.alpha.size());
  Require(count <= kMaximumRobustScenarios,
          robust.interval ? "design.robust.scenarios" : "design.robust.alpha",
          "a robust design takes at most " + std::to_string(kMaximumRobustScenarios) +
              " scenarios (each adds a model and an LMI block; got " + std::to_string(count) +
              ")");
  const std::vector<double> alphas = RobustAlphas(robust);
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    RequireModelStates(ScenarioPlant(spec, alphas[i]), spec.model_ora.pairs,
                       "design.robust.alpha[" + std::to_string(i) + "]");
  }
}

// Round r simulates and fits all r·N samples so far: R N samples in the last record and
// N R(R+1)/2 simulated in all.
void RequireBoundedCampaign(const JobSpec& spec) {
  const std::int64_t rounds = spec.campaign.rounds;
  const std::int64_t per_round = spec.campaign.samples_per_round;  // ≤ 10^6, rounds ≤ 50
  Require(rounds * per_round <= kMaximumCampaignRecordSamples, "campaign.samples_per_round",
          "rounds × samples_per_round must be at most 10^7 samples (the record every round "
          "fits; got " + std::to_string(rounds) + " × " + std::to_string(per_round) + ")");
  const std::int64_t simulated = per_round * rounds * (rounds + 1) / 2;
  Require(simulated <= kMaximumSimulatedSamples, "campaign.rounds",
          "samples_per_round × rounds (rounds + 1) / 2 must be at most 10^9 simulated samples "
          "(got " + std::to_string(simulated) + ")");
}

}  // namespace

int ModelStatesBound(const FractionalTransferFunction& plant, int pairs) {
  double highest_order = 0.0;
  std::set<double> fractional_parts;
  for (const auto* side : {&plant.numerator, &plant.denominator}) {
    for (const FractionalTerm& term : *side) {
      highest_order = std::max(highest_order, term.order);
      const double fraction = term.order - std::floor(term.order);
      if (fraction > 0.0) fractional_parts.insert(fraction);
    }
  }
  // Orders are ≤ 50 (ValidatedPlant), so neither sum can overflow.
  return static_cast<int>(std::ceil(highest_order)) +
         2 * pairs * static_cast<int>(fractional_parts.size());
}

void RequireBoundedAdvice(const JobSpec& spec) {
  RequireModelStates(spec.plant, spec.advise.max_pairs, "advise.max_pairs");
  const int states = ModelStatesBound(spec.plant, kDefaultReferencePairs);
  Require(states <= kMaximumModelStates, "plant",
          "the advisor's reference (50 pairs) would have up to " + std::to_string(states) +
              " states; at most " + std::to_string(kMaximumModelStates) +
              " are allowed (a plant with this many fractional orders cannot be advised)");
}

void RequireBoundedWork(const JobSpec& spec) {
  RequireModelStates(spec.plant, spec.model_ora.pairs, "model_ora.pairs");
  if (spec.kind == JobKind::kAdvise) RequireBoundedAdvice(spec);
  if (spec.kind == JobKind::kSimulate || spec.kind == JobKind::kExperiment ||
      spec.kind == JobKind::kAdvise || spec.kind == JobKind::kCampaign)
    RequireModelStates(spec.plant, spec.plant_ora.pairs, "plant_ora.pairs");
  RequireBoundedRobustDesign(spec);
  if (spec.kind == JobKind::kCampaign) RequireBoundedCampaign(spec);
  if (spec.kind != JobKind::kExperiment) return;
  // A minimum-power search runs every run once per power level it evaluates.
  const bool search = spec.experiment.mode == ExperimentMode::kMinPower;
  const std::int64_t rows = search ? spec.experiment.min_power.max_steps
                                   : std::max<std::int64_t>(1, spec.experiment.power_bounds.size());
  const std::string per_row = search ? "experiment.max_steps" : "power bounds";
  const std::int64_t runs = static_cast<std::int64_t>(spec.experiment.runs) * rows;
  Require(runs <= kMaximumExperimentRuns, "experiment.runs",
          "runs × " + per_row + " must be at most 10^5 identifications (got " +
              std::to_string(spec.experiment.runs) + " × " + std::to_string(rows) + " = " +
              std::to_string(runs) + ")");
  const std::int64_t samples = runs * spec.samples;  // ≤ 10^5 · 10^7: no overflow
  Require(samples <= kMaximumSimulatedSamples, "samples",
          "runs × " + per_row + " × samples must be at most 10^9 simulated samples (got " +
              std::to_string(runs) + " × " + std::to_string(spec.samples) + " = " +
              std::to_string(samples) + ")");
}

}  // namespace foid
