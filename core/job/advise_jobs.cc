#include "core/job/advise_jobs.h"

#include <algorithm>

#include "core/design/ora_advisor.h"
#include "core/invalid_argument.h"
#include "core/job/design_jobs.h"
#include "core/job/identify_jobs.h"
#include "core/job/job_work_bounds.h"
#include "core/job/result_parts.h"

namespace foid {
namespace {

bool SameOra(const OraOptions& a, const OraOptions& b) {
  return a.pairs == b.pairs && a.band_low_rad_s == b.band_low_rad_s &&
         a.band_high_rad_s == b.band_high_rad_s && a.method == b.method;
}

AdvisedFree AdvisedFreeOf(const JobSpec& spec) {
  if (spec.free_set == FreeSet::kNumerator) return AdvisedFree::kNumerator;
  if (spec.free_set == FreeSet::kDenominator) return AdvisedFree::kDenominator;
  return AdvisedFree::kAll;
}

result::OraCandidate CandidateResult(const OraCandidate& candidate) {
  return {OraResult(candidate.ora), candidate.states,    candidate.parameters,
          candidate.bias_power,     candidate.quadrature_error, candidate.error_power,
          candidate.ratio,          candidate.ratio <= 1.0};
}

result::Advice AdviceResult(const OraAdvice& advice, const OraAdviceProblem& problem, bool designed) {
  result::Advice out;
  out.criterion = "bias_power <= error_power = noise_variance * parameters / samples";
  out.units = {"rad/s", "(output units)^2", "(output units)^2", "(input units)^2"};
  out.reference = {OraResult(advice.reference), advice.reference_from_spec ? "plant_ora" : "default",
                   advice.reference_change};
  out.data_band = {advice.data_band_low_rad_s, advice.data_band_high_rad_s};
  out.input = {designed ? "design" : "white", problem.spectrum[0], static_cast<int>(problem.spectrum.size())};
  out.noise_variance = problem.noise_variance;
  out.samples = problem.samples;
  double quadrature_error = advice.model_ora.quadrature_error;
  for (const OraCandidate& candidate : advice.candidates) {
    out.candidates.push_back(CandidateResult(candidate));
    quadrature_error = std::max(quadrature_error, candidate.quadrature_error);
  }
  out.quadrature = {advice.grid_points, quadrature_error};
  if (advice.chosen) {
    out.chosen = static_cast<int>(*advice.chosen);
    out.choice = CandidateResult(advice.candidates[*advice.chosen]);
  }
  out.model_ora = CandidateResult(advice.model_ora);
  out.warnings = advice.warnings;
  return out;
}

}  // namespace

JobSpec AsAdviseSpec(JobSpec spec) {
  if (spec.kind == JobKind::kDesign || spec.kind == JobKind::kExperiment) {
    spec.advise.has_design = true;
    const auto& bounds = spec.experiment.power_bounds;
    if (spec.kind == JobKind::kExperiment && !bounds.empty())
      spec.design.power_bound = *std::max_element(bounds.begin(), bounds.end());
  } else if (spec.kind == JobKind::kSimulate && !spec.input.samples) {
    spec.advise.input_power = spec.input.power;
  }
  spec.kind = JobKind::kAdvise;
  RequireBoundedAdvice(spec);
  return spec;
}

JobResult RunAdviseJob(const JobSpec& spec, const PlantModel& model, const std::vector<int>& free) {
  OraAdviceProblem problem;
  problem.plant = spec.plant;
  problem.model_ora = spec.model_ora;
  problem.sampling_period_s = spec.sampling_period_s;
  problem.samples = spec.samples;
  problem.noise_variance = spec.noise_variance;
  problem.max_pairs = spec.advise.max_pairs;
  problem.free = AdvisedFreeOf(spec);
  if (!SameOra(spec.plant_ora, spec.model_ora) &&
      IsFinerReference(spec.plant_ora, spec.model_ora, spec.sampling_period_s, spec.samples,
                       spec.advise.max_pairs))
    problem.reference = spec.plant_ora;
  AdviseResult result;
  if (spec.advise.has_design) {
    const SpecDesign designed = DesignSpecInput(spec, model, free);
    result.design = result::AdviceDesign{designed.report.spectrum, designed.report.objective,
                                         spec.design.power_bound};
    if (designed.error) return FinishedJob(JobKind::kAdvise, designed.error, std::move(result));
    problem.spectrum = designed.design.c;
  } else {
    problem.spectrum = {spec.advise.input_power};
  }
  result.advice = AdviceResult(AdviseOra(problem), problem, spec.advise.has_design);
  return FinishedJob(JobKind::kAdvise, std::nullopt, std::move(result));
}

}  // namespace foid
