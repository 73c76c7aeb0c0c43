#include "server/job_views.h"

#include "server/spread_plan.h"
#include "server/store/job_state.h"
#include "server/time_format.h"

namespace foid::server {
namespace {

using nlohmann::json;

json OptionalTime(const std::optional<double>& unix_seconds) {
  return unix_seconds ? json(FormatUtc(*unix_seconds)) : json(nullptr);
}

json OptionalNumber(const std::optional<double>& value) {
  return value ? json(*value) : json(nullptr);
}

json ErrorJson(const std::string& error_json) {
  if (error_json.empty()) return nullptr;
  return json::parse(error_json, nullptr, /*allow_exceptions=*/false);
}

}  // namespace

json JobStatusJson(const store::JobRecord& job) {
  const std::string part_of = PartOf(job.request_id);
  return {{"job", job.id},
          {"kind", job.kind},
          {"state", store::ToString(job.state)},
          {"progress", job.progress},
          {"message", job.message},
          {"error", ErrorJson(job.error_json)},
          {"created_at", FormatUtc(job.created_at)},
          {"started_at", OptionalTime(job.started_at)},
          {"finished_at", OptionalTime(job.finished_at)},
          {"attempts", job.attempts},
          {"units", {{"total", job.units_total}, {"done", job.units_done}}},
          {"alpha", OptionalNumber(job.alpha)},
          {"objective", job.objective.empty() ? json(nullptr) : json(job.objective)},
          {"power_bound", {{"min", OptionalNumber(job.power_bound_min)},
                           {"max", OptionalNumber(job.power_bound_max)}}},
          {"time_limit_s", job.time_limit_s > 0 ? json(job.time_limit_s) : json(nullptr)},
          {"part_of", part_of.empty() ? json(nullptr) : json(part_of)}};
}

json JobResultJson(const store::JobRecord& job) {
  if (!job.result_json.empty()) return json::parse(job.result_json);
  return {{"job", job.id},
          {"kind", job.kind},
          {"status", store::ToString(job.state)},
          {"error", ErrorJson(job.error_json)},
          {"timing", nullptr},
          {"result", nullptr}};
}

}  // namespace foid::server
