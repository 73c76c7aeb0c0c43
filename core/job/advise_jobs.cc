#include "core/job/advise_jobs.h"

#include <algorithm>

#include "core/design/ora_advisor.h"
#include "core/invalid_argument.h"
#include "core/job/design_jobs.h"
#include "core/job/identify_jobs.h"
#include "core/job/job_work_bounds.h"

namespace foid {
namespace {

using nlohmann::json;

bool SameOra(const OraOptions& a, const OraOptions& b) {
  return a.pairs == b.pairs && a.band_low_rad_s == b.band_low_rad_s &&
         a.band_high_rad_s == b.band_high_rad_s && a.method == b.method;
}

AdvisedFree AdvisedFreeOf(const JobSpec& spec) {
  if (spec.free_set == FreeSet::kNumerator) return AdvisedFree::kNumerator;
  if (spec.free_set == FreeSet::kDenominator) return AdvisedFree::kDenominator;
  return AdvisedFree::kAll;
}

json CandidateJson(const OraCandidate& candidate) {
  json out = OraJson(candidate.ora);
  out.update({{"states", candidate.states},
              {"parameters", candidate.parameters},
              {"bias_power", candidate.bias_power},
              {"quadrature_error", candidate.quadrature_error},
              {"error_power", candidate.error_power},
              {"ratio", candidate.ratio},
              {"meets", candidate.ratio <= 1.0}});
  return out;
}

json AdviceJson(const OraAdvice& advice, const OraAdviceProblem& problem, bool designed) {
  json candidates = json::array();
  double quadrature_error = advice.model_ora.quadrature_error;
  for (const OraCandidate& candidate : advice.candidates) {
    candidates.push_back(CandidateJson(candidate));
    quadrature_error = std::max(quadrature_error, candidate.quadrature_error);
  }
  json reference = OraJson(advice.reference);
  reference["source"] = advice.reference_from_spec ? "plant_ora" : "default";
  reference["change"] = advice.reference_change;
  return {{"criterion", "bias_power <= error_power = noise_variance * parameters / samples"},
          {"units", {{"band", "rad/s"}, {"bias_power", "(output units)^2"},
                     {"error_power", "(output units)^2"}, {"input_power", "(input units)^2"}}},
          {"reference", reference},
          {"data_band", {advice.data_band_low_rad_s, advice.data_band_high_rad_s}},
          {"input", {{"source", designed ? "design" : "white"},
                     {"power", problem.spectrum[0]},
                     {"fir_length", problem.spectrum.size()}}},
          {"noise_variance", problem.noise_variance},
          {"samples", problem.samples},
          {"quadrature", {{"grid_points", advice.grid_points}, {"max_error", quadrature_error}}},
          {"candidates", candidates},
          {"chosen", advice.chosen ? json(*advice.chosen) : json(nullptr)},
          {"choice", advice.chosen ? CandidateJson(advice.candidates[*advice.chosen]) : json(nullptr)},
          {"model_ora", CandidateJson(advice.model_ora)},
          {"warnings", advice.warnings}};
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

json RunAdviseJob(const JobSpec& spec, const PlantModel& model, const std::vector<int>& free) {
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
  json design = nullptr;
  if (spec.advise.has_design) {
    const SpecDesign designed = DesignSpecInput(spec, model, free);
    if (!designed.error.is_null())
      return {{"kind", "advise"}, {"status", "failed"}, {"error", designed.error},
              {"result", {{"design", designed.design_json}}}};
    problem.spectrum = designed.design.c;
    design = {{"spectrum", designed.design_json["spectrum"]},
              {"objective", designed.design_json["objective"]},
              {"power_bound", spec.design.power_bound ? json(*spec.design.power_bound) : json(nullptr)}};
  } else {
    problem.spectrum = {spec.advise.input_power};
  }
  const OraAdvice advice = AdviseOra(problem);
  return {{"kind", "advise"},
          {"status", "done"},
          {"error", nullptr},
          {"result", {{"advice", AdviceJson(advice, problem, spec.advise.has_design)},
                      {"design", design}}}};
}

}  // namespace foid
