#include "server/request_handlers.h"

#include <exception>
#include <unistd.h>

#include "core/invalid_argument.h"
#include "core/job/job_spec.h"
#include "core/job/json_reader.h"
#include "server/job_views.h"
#include "server/result_pages.h"
#include "server/scheduler.h"
#include "server/store/job_state.h"
#include "server/time_format.h"

namespace foid::server {
namespace {

using nlohmann::json;
using transport::ReplyStatus;

constexpr int kMaximumPageSize = 1000;
// The tolerance of an exact `alpha` filter: orders are typed by people (0.9), stored as the
// parsed double, and compared as such; 1e-9 absorbs nothing but representation.
constexpr double kAlphaTolerance = 1e-9;

json ErrorBody(const std::string& field, const std::string& rule) {
  return {{"error", {{"field", field}, {"rule", rule}}}};
}

// A request for one job: {"job": "<id>"}.
std::string ReadJobId(const json& body) {
  RequireObject(body, "body");
  JsonObjectReader reader(body, "");
  std::string job_id = reader.String("job");
  reader.Finish();
  Require(!job_id.empty(), "job", "must be a job id");
  return job_id;
}

std::optional<store::JobState> ReadState(JsonObjectReader& reader) {
  const std::optional<std::string> name = reader.OptionalString("status");
  if (!name) return std::nullopt;
  const std::optional<store::JobState> state = store::JobStateFromString(*name);
  Require(state.has_value(), "status",
          "must be queued, running, done, failed or cancelled (got \"" + *name + "\")");
  return state;
}

std::optional<std::string> ReadKind(JsonObjectReader& reader) {
  std::optional<std::string> kind = reader.OptionalString("kind");
  Require(!kind || JobKindFromName(*kind), "kind",
          "must be " + JobKindNames() + " (got \"" + kind.value_or("") + "\")");
  return kind;
}

void ReadPaging(JsonObjectReader& reader, store::JobFilter& filter) {
  if (auto limit = reader.OptionalInteger("limit")) {
    Require(*limit >= 1 && *limit <= kMaximumPageSize, "limit",
            "must be from 1 to 1000 (got " + std::to_string(*limit) + ")");
    filter.limit = static_cast<int>(*limit);
  }
  if (auto offset = reader.OptionalInteger("offset")) {
    Require(*offset >= 0 && *offset <= 1'000'000'000, "offset",
            "must be ≥ 0 (got " + std::to_string(*offset) + ")");
    filter.offset = static_cast<int>(*offset);
  }
}

std::optional<double> ReadTime(JsonObjectReader& reader, const std::string& key) {
  if (!reader.Has(key)) return std::nullopt;
  const json& value = reader.Value(key);
  if (value.is_number()) return value.get<double>();
  Require(value.is_string(), key, "must be a UTC time text or unix seconds");
  return ParseUtc(value.get<std::string>(), key);
}

void RequireOrdered(const std::optional<double>& low, const std::optional<double>& high,
                    const std::string& field) {
  Require(!low || !high || *low <= *high, field, "the lower end must not exceed the upper end");
}

json Page(const std::vector<store::JobRecord>& jobs, int total, const store::JobFilter& filter,
          bool with_results) {
  json rows = json::array();
  for (const store::JobRecord& job : jobs) {
    json row = JobStatusJson(job);
    if (with_results) row["result"] = job.result_json.empty() ? json(nullptr) : JobResultJson(job)["result"];
    rows.push_back(std::move(row));
  }
  return {{"jobs", rows}, {"total", total}, {"limit", filter.limit}, {"offset", filter.offset}};
}

}  // namespace

RequestHandlers::RequestHandlers(store::JobStore& store, Scheduler& scheduler,
                                 AdmissionPolicy policy, DaemonIdentity identity,
                                 std::function<void(const transport::JobEventMessage&)> publish_event)
    : store_(store),
      scheduler_(scheduler),
      policy_(policy),
      identity_(std::move(identity)),
      publish_event_(std::move(publish_event)),
      handlers_{{"submit", &RequestHandlers::Submit}, {"status", &RequestHandlers::Status},
                {"result", &RequestHandlers::Result}, {"list", &RequestHandlers::List},
                {"query", &RequestHandlers::Query},   {"cancel", &RequestHandlers::Cancel},
                {"health", &RequestHandlers::Health}} {}

transport::ReplyMessage RequestHandlers::Handle(const transport::RequestMessage& request) {
  transport::ReplyMessage reply;
  reply.request_id = request.request_id;
  reply.client_id = request.client_id;
  Outcome outcome;
  try {
    Require(!request.request_id.empty(), "request_id", "must not be empty");
    const auto handler = handlers_.find(request.method);
    Require(handler != handlers_.end(), "method",
            "must be submit, status, result, list, query, cancel or health (got \"" +
                request.method + "\")");
    Require(request.body.size() <= transport::kMaxBodyBytes, "body",
            "must be at most 16 MiB (got " + std::to_string(request.body.size()) + " bytes)");
    const json body = request.body.empty() ? json::object() : json::parse(request.body);
    outcome = (this->*handler->second)(request, body);
  } catch (const InvalidArgument& error) {
    outcome = {ReplyStatus::kInvalidRequest, ErrorBody(error.field(), error.rule())};
  } catch (const json::parse_error& error) {
    outcome = {ReplyStatus::kInvalidRequest,
               ErrorBody("body", std::string("must be JSON: ") + error.what())};
  } catch (const std::exception& error) {
    outcome = {ReplyStatus::kInternalError, ErrorBody("daemon", error.what())};
  }
  if (outcome.status != ReplyStatus::kOk && outcome.body.contains("error") &&
      outcome.body["error"].is_object()) {
    const json& error = outcome.body["error"];
    reply.error = error.value("field", "") + ": " + error.value("rule", "");
  }
  reply.status = outcome.status;
  reply.body = outcome.body.dump();
  return reply;
}

namespace {

// An identify job may name a finished simulate job as its data ("data_from": JOB_ID): the
// daemon copies that job's u and y into the spec, so the stored spec is self-contained and
// runs the same way as `foid run` would with that data inline.
json ResolveDataFrom(store::JobStore& store, json spec) {
  if (!spec.is_object() || !spec.contains("data_from")) return spec;
  Require(spec["data_from"].is_string(), "data_from", "must be the id of a simulate job");
  Require(!spec.contains("data"), "data_from", "give data or data_from, not both");
  const std::string source_id = spec["data_from"].get<std::string>();
  const std::optional<store::JobRecord> source = store.Find(source_id);
  Require(source.has_value(), "data_from", "no job has the id " + source_id);
  Require(source->kind == "simulate" && source->state == store::JobState::kDone, "data_from",
          "must name a simulate job that is done (" + source_id + " is a " + source->kind +
              " job, " + store::ToString(source->state) + ")");
  const json simulation = json::parse(source->result_json)["result"]["simulation"];
  spec.erase("data_from");
  spec["data"] = {{"u", simulation["u"]}, {"y", simulation["y"]}};
  return spec;
}

}  // namespace

RequestHandlers::Outcome RequestHandlers::Submit(const transport::RequestMessage& request,
                                                 const json& body) {
  const store::SubmitOutcome submitted = store_.Submit(
      AdmitJob(ResolveDataFrom(store_, body), request.request_id, request.client_id, policy_));
  // Acknowledged only now: Submit returns after the commit (synchronous=FULL).
  if (!submitted.duplicate) {
    publish_event_({submitted.job.id, "queued", 0.0, ""});
    scheduler_.Notify();
  }
  return {ReplyStatus::kOk,
          {{"job", submitted.job.id},
           {"state", store::ToString(submitted.job.state)},
           {"duplicate", submitted.duplicate},
           {"units", submitted.job.units_total}}};
}

RequestHandlers::Outcome RequestHandlers::Status(const transport::RequestMessage&,
                                                 const json& body) {
  const std::string job_id = ReadJobId(body);
  const std::optional<store::JobRecord> job = store_.FindStatus(job_id);
  if (!job) return {ReplyStatus::kNotFound, ErrorBody("job", "no job has the id " + job_id)};
  return {ReplyStatus::kOk, JobStatusJson(*job)};
}

RequestHandlers::Outcome RequestHandlers::Result(const transport::RequestMessage&,
                                                 const json& body) {
  // {"job": ID} or {"job": ID, "offset": B}: one page of a large result (result_pages.h).
  RequireObject(body, "body");
  JsonObjectReader reader(body, "");
  const std::string job_id = reader.String("job");
  const std::optional<std::int64_t> offset = reader.OptionalInteger("offset");
  reader.Finish();
  Require(!job_id.empty(), "job", "must be a job id");
  const std::optional<store::JobRecord> job = store_.FindStatus(job_id);
  if (!job) return {ReplyStatus::kNotFound, ErrorBody("job", "no job has the id " + job_id)};
  if (!store::IsTerminal(job->state)) {
    json pending = ErrorBody("job", std::string("has not finished (it is ") +
                                        store::ToString(job->state) + ")");
    pending["status"] = JobStatusJson(*job);
    return {ReplyStatus::kUnavailable, pending};
  }
  return {job->state == store::JobState::kDone ? ReplyStatus::kOk : ReplyStatus::kJobFailed,
          ResultReplyBody(store_, *job, offset)};
}

RequestHandlers::Outcome RequestHandlers::List(const transport::RequestMessage&,
                                               const json& body) {
  RequireObject(body, "body");
  JsonObjectReader reader(body, "");
  store::JobFilter filter;
  filter.kind = ReadKind(reader);
  filter.state = ReadState(reader);
  ReadPaging(reader, filter);
  reader.Finish();
  return {ReplyStatus::kOk, Page(store_.Query(filter), store_.Count(filter), filter, false)};
}

RequestHandlers::Outcome RequestHandlers::Query(const transport::RequestMessage&,
                                                const json& body) {
  RequireObject(body, "body");
  JsonObjectReader reader(body, "");
  store::JobFilter filter;
  filter.kind = ReadKind(reader);
  filter.state = ReadState(reader);
  if (auto alpha = reader.OptionalNumber("alpha")) {
    filter.alpha_min = *alpha - kAlphaTolerance;
    filter.alpha_max = *alpha + kAlphaTolerance;
  }
  if (auto low = reader.OptionalNumber("alpha_min")) filter.alpha_min = *low;
  if (auto high = reader.OptionalNumber("alpha_max")) filter.alpha_max = *high;
  RequireOrdered(filter.alpha_min, filter.alpha_max, "alpha_min");
  if (auto objective = reader.OptionalString("objective")) {
    Require(DesignObjectiveFromName(*objective).has_value(), "objective",
            "must be " + DesignObjectiveNames() + " (got \"" + *objective + "\")");
    filter.objective = *objective;
  }
  filter.power_bound_min = reader.OptionalNumber("power_bound_min");
  filter.power_bound_max = reader.OptionalNumber("power_bound_max");
  RequireOrdered(filter.power_bound_min, filter.power_bound_max, "power_bound_min");
  filter.created_after = ReadTime(reader, "created_after");
  filter.created_before = ReadTime(reader, "created_before");
  RequireOrdered(filter.created_after, filter.created_before, "created_after");
  bool with_results = false;
  if (reader.Has("include_results")) {
    const json& value = reader.Value("include_results");
    Require(value.is_boolean(), "include_results", "must be true or false");
    with_results = value.get<bool>();
  }
  ReadPaging(reader, filter);
  reader.Finish();
  filter.include_documents = with_results;
  return {ReplyStatus::kOk, Page(store_.Query(filter), store_.Count(filter), filter, with_results)};
}

RequestHandlers::Outcome RequestHandlers::Cancel(const transport::RequestMessage&,
                                                 const json& body) {
  const std::string job_id = ReadJobId(body);
  const std::optional<store::JobRecord> before = store_.FindStatus(job_id);
  if (!before) return {ReplyStatus::kNotFound, ErrorBody("job", "no job has the id " + job_id)};
  const std::optional<store::JobState> after = store_.Cancel(job_id);
  const bool cancelled_now = !store::IsTerminal(before->state) && after == store::JobState::kCancelled;
  if (cancelled_now) {
    scheduler_.CancelJob(job_id);
    publish_event_({job_id, "cancelled", before->progress, "cancelled by request"});
  }
  return {ReplyStatus::kOk,
          {{"job", job_id},
           {"state", store::ToString(after.value_or(before->state))},
           {"cancelled", cancelled_now}}};
}

RequestHandlers::Outcome RequestHandlers::Health(const transport::RequestMessage&,
                                                 const json&) {
  const store::StateCounts counts = store_.Counts();
  const double now = UnixNow();
  return {ReplyStatus::kOk,
          {{"daemon",
            {{"id", identity_.daemon_id},
             {"pid", static_cast<long>(getpid())},
             {"version", FOID_VERSION},
             {"domain", identity_.domain_id},
             {"database", identity_.database_path},
             {"started_at", FormatUtc(identity_.started_at)},
             {"uptime_s", now - identity_.started_at}}},
           {"workers", {{"total", scheduler_.workers()}, {"busy", scheduler_.busy_workers()}}},
           {"jobs",
            {{"queued", counts.queued},
             {"running", counts.running},
             {"done", counts.done},
             {"failed", counts.failed},
             {"cancelled", counts.cancelled}}}}};
}

}  // namespace foid::server
