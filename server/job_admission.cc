#include "server/job_admission.h"

#include <algorithm>

#include "core/invalid_argument.h"
#include "core/job/design_jobs.h"
#include "core/job/experiment_units.h"
#include "core/job/job_spec.h"
#include "core/job/json_text.h"
#include "server/spread_plan.h"

namespace foid::server {

store::NewJob AdmitJob(const nlohmann::json& spec_document, const std::string& request_id,
                       const std::string& client_id, const AdmissionPolicy& policy) {
  const JobSpec spec = ParseJobSpec(spec_document);
  store::NewJob job;
  job.request_id = request_id;
  job.client_id = client_id;
  job.kind = spec.kind;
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
  const int runs_per_unit = policy.exact_units_by_samples
                                ? RunsPerUnitByCost(spec, policy.runs_per_unit)
                                : policy.runs_per_unit;
  for (const JobUnit& unit : PlanJobUnits(spec, runs_per_unit))
    job.units.push_back(ToJson(unit).dump());
  // A part is known by its request id (list hides it and names its parent from it), so the id
  // and the spec's placement.part must agree, and no other job may take a part's id.
  if (const std::optional<JobPart>& part = spec.placement.part) {
    const std::string expected = PartRequestId(part->coordinator, part->parent_job, part->index);
    Require(request_id == expected, "placement.part",
            "a part must be submitted with the request id " + expected + " (got \"" +
                request_id + "\")");
  } else {
    Require(request_id.rfind(store::kPartRequestIdPrefix, 0) != 0, "request_id",
            "must not begin with \"" + std::string(store::kPartRequestIdPrefix) +
                "\", which only the parts of spread experiments use (got \"" + request_id + "\")");
  }
  return job;
}

}  // namespace foid::server
