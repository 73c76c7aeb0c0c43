#include "core/job/job_work_bounds.h"

#include <cmath>
#include <set>

#include "core/design/ora_advisor.h"
#include "core/invalid_argument.h"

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
      spec.kind == JobKind::kAdvise)
    RequireModelStates(spec.plant, spec.plant_ora.pairs, "plant_ora.pairs");
  if (spec.kind != JobKind::kExperiment) return;
  const std::int64_t rows = std::max<std::int64_t>(1, spec.experiment.power_bounds.size());
  const std::int64_t runs = static_cast<std::int64_t>(spec.experiment.runs) * rows;
  Require(runs <= kMaximumExperimentRuns, "experiment.runs",
          "runs × power bounds must be at most 10^5 identifications (got " +
              std::to_string(spec.experiment.runs) + " × " + std::to_string(rows) + " = " +
              std::to_string(runs) + ")");
  const std::int64_t samples = runs * spec.samples;  // ≤ 10^5 · 10^7: no overflow
  Require(samples <= kMaximumSimulatedSamples, "samples",
          "runs × power bounds × samples must be at most 10^9 simulated samples (got " +
              std::to_string(runs) + " × " + std::to_string(spec.samples) + " = " +
              std::to_string(samples) + ")");
}

}  // namespace foid
