#include "server/job_admission.h"

#include <algorithm>

#include "core/job/design_jobs.h"
#include "core/job/experiment_units.h"
#include "core/job/job_spec.h"
#include "core/job/json_text.h"

namespace foid::server {

store::NewJob AdmitJob(const nlohmann::json& spec_document, const std::string& request_id,
                       const std::string& client_id, const AdmissionPolicy& policy) {
  const JobSpec spec = ParseJobSpec(spec_document);
  store::NewJob job;
  job.request_id = request_id;
  job.client_id = client_id;
  job.kind = ToString(spec.kind);
  job.spec_json = DumpJson(spec_document);
  job.alpha = spec.alpha;
  if (spec.kind == JobKind::kDesign || spec.kind == JobKind::kExperiment) {
    job.objective = ToString(spec.design.objective);
    std::vector<double> bounds;
    if (spec.kind == JobKind::kExperiment) {
      for (const std::optional<double>& bound : ExperimentPowerBounds(spec))
        if (bound) bounds.push_back(*bound);
    } else if (spec.design.power_bound) {
      bounds.push_back(*spec.design.power_bound);
    }
    if (!bounds.empty()) {
      job.power_bound_min = *std::min_element(bounds.begin(), bounds.end());
      job.power_bound_max = *std::max_element(bounds.begin(), bounds.end());
    }
  }
  job.time_limit_s = spec.time_limit_s > 0 ? spec.time_limit_s : policy.default_time_limit_s;
  for (const JobUnit& unit : PlanJobUnits(spec, policy.runs_per_unit))
    job.units.push_back(ToJson(unit).dump());
  return job;
}

}  // namespace foid::server
