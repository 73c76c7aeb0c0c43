#include "server/job_views.h"

#include "core/invariant.h"
#include "core/job/job_result.h"
#include "core/job/json_archive.h"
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
  // Inserted one by one: a braced initializer list copies every value once more through
  // nlohmann's json_ref, which made this function a third of a `status` request (callgrind).
  json status(json::value_t::object);
  json::object_t& fields = status.get_ref<json::object_t&>();
  const auto optional_text = [](const std::string& text) {
    return text.empty() ? json(nullptr) : json(text);
  };
  fields.emplace("job", job.id);
  fields.emplace("kind", ToString(job.kind));
  fields.emplace("state", store::ToString(job.state));
  fields.emplace("progress", job.progress);
  fields.emplace("message", job.message);
  fields.emplace("error", ErrorJson(job.error_json));
  fields.emplace("created_at", FormatUtc(job.created_at));
  fields.emplace("started_at", OptionalTime(job.started_at));
  fields.emplace("finished_at", OptionalTime(job.finished_at));
  fields.emplace("attempts", job.attempts);
  json units(json::value_t::object);
  units.get_ref<json::object_t&>().emplace("total", job.units_total);
  units.get_ref<json::object_t&>().emplace("done", job.units_done);
  fields.emplace("units", std::move(units));
  fields.emplace("alpha", OptionalNumber(job.alpha));
  fields.emplace("objective", optional_text(job.objective));
  json power_bound(json::value_t::object);
  power_bound.get_ref<json::object_t&>().emplace("min", OptionalNumber(job.power_bound_min));
  power_bound.get_ref<json::object_t&>().emplace("max", OptionalNumber(job.power_bound_max));
  fields.emplace("power_bound", std::move(power_bound));
  fields.emplace("time_limit_s", job.time_limit_s > 0 ? json(job.time_limit_s) : json(nullptr));
  fields.emplace("part_of", optional_text(PartOf(job.request_id)));
  return status;
}

json JobResultJson(const store::JobRecord& job) {
  if (!job.result_json.empty()) return json::parse(job.result_json);
  // A terminal job without a stored document: cancelled, or failed before any unit ran.
  FOID_INVARIANT(store::IsTerminal(job.state));
  JobResult result;
  result.job = job.id;
  result.kind = job.kind;
  result.status = job.state == store::JobState::kCancelled ? JobStatus::kCancelled
                  : job.state == store::JobState::kDone    ? JobStatus::kDone
                                                           : JobStatus::kFailed;
  const json error = ErrorJson(job.error_json);
  if (error.is_object()) result.error = FromJson<JobError>(error, "error");
  return ToJson(result);
}

}  // namespace foid::server
