#include "server/request_decoder.h"

#include "core/invalid_argument.h"
#include "core/job/enum_names.h"
#include "core/job/job_kind.h"
#include "core/job/job_spec.h"
#include "core/job/json_reader.h"
#include "core/job/json_text.h"
#include "server/time_format.h"

namespace foid::server {
namespace {

using nlohmann::json;

constexpr int kMaximumPageSize = 1000;
// The tolerance of an exact `alpha` filter: orders are typed by people (0.9), stored as the
// parsed double, and compared as such; 1e-9 absorbs nothing but representation.
constexpr double kAlphaTolerance = 1e-9;

std::optional<store::JobState> ReadState(JsonObjectReader& reader) {
  const std::optional<std::string> name = reader.OptionalString("status");
  if (!name) return std::nullopt;
  const std::optional<store::JobState> state = store::JobStateFromString(*name);
  Require(state.has_value(), "status",
          "must be queued, running, done, failed or cancelled (got \"" + *name + "\")");
  return state;
}

std::optional<JobKind> ReadKind(JsonObjectReader& reader) {
  const std::optional<std::string> name = reader.OptionalString("kind");
  if (!name) return std::nullopt;
  return RequireEnumName<JobKind>(*name, "kind");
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
  // The parts of spread experiments are their parents' business: shown only when asked for.
  filter.include_parts = false;
  if (reader.Has("parts")) {
    const json& value = reader.Value("parts");
    Require(value.is_boolean(), "parts", "must be true or false");
    filter.include_parts = value.get<bool>();
  }
}

std::optional<double> ReadTime(JsonObjectReader& reader, const std::string& key) {
  if (!reader.Has(key)) return std::nullopt;
  const json& value = reader.Value(key);
  if (value.is_number()) return ReadFiniteNumber(value, key);
  Require(value.is_string(), key, "must be a UTC time text or unix seconds");
  return ParseUtc(value.get<std::string>(), key);
}

void RequireOrdered(const std::optional<double>& low, const std::optional<double>& high,
                    const std::string& field) {
  Require(!low || !high || *low <= *high, field, "the lower end must not exceed the upper end");
}

}  // namespace

json DecodeRequestBody(const transport::RequestMessage& request) {
  Require(!request.request_id.empty(), "request_id", "must not be empty");
  // Size before a byte is parsed, depth while parsing (ParseJsonText): a hostile body costs
  // at most one bounded pass and never the stack.
  Require(request.body.size() <= transport::kMaxBodyBytes, "body",
          "must be at most 16 MiB (got " + std::to_string(request.body.size()) + " bytes)");
  if (request.body.empty()) return json::object();
  return ParseJsonText(request.body, "body", {.max_bytes = transport::kMaxBodyBytes});
}

std::string ReadJobId(const json& body) {
  RequireObject(body, "body");
  JsonObjectReader reader(body, "");
  std::string job_id = reader.String("job");
  reader.Finish();
  Require(!job_id.empty(), "job", "must be a job id");
  return job_id;
}

ResultRequest ReadResultBody(const json& body) {
  RequireObject(body, "body");
  JsonObjectReader reader(body, "");
  ResultRequest request;
  request.job_id = reader.String("job");
  request.offset = reader.OptionalInteger("offset");
  reader.Finish();
  Require(!request.job_id.empty(), "job", "must be a job id");
  return request;
}

JobQuery ReadListBody(const json& body) {
  RequireObject(body, "body");
  JsonObjectReader reader(body, "");
  JobQuery query;
  query.filter.kind = ReadKind(reader);
  query.filter.state = ReadState(reader);
  ReadPaging(reader, query.filter);
  reader.Finish();
  return query;
}

JobQuery ReadQueryBody(const json& body) {
  RequireObject(body, "body");
  JsonObjectReader reader(body, "");
  JobQuery query;
  store::JobFilter& filter = query.filter;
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
  if (reader.Has("include_results")) {
    const json& value = reader.Value("include_results");
    Require(value.is_boolean(), "include_results", "must be true or false");
    query.include_results = value.get<bool>();
  }
  ReadPaging(reader, filter);
  reader.Finish();
  // Results are read one by one, within the reply's bound (server/query_page.h), never all
  // at once with the page.
  filter.include_documents = false;
  return query;
}

PruneRequest ReadPruneBody(const json& body) {
  constexpr double kMaximumDays = 36500;  // a century: beyond it every job is younger
  RequireObject(body, "body");
  JsonObjectReader reader(body, "");
  PruneRequest request;
  request.older_than_days = reader.Number("older_than_days");
  Require(request.older_than_days >= 0 && request.older_than_days <= kMaximumDays,
          "older_than_days", "must be from 0 to 36500 days (got " +
                                 std::to_string(request.older_than_days) + ")");
  if (const std::optional<std::string> name = reader.OptionalString("status")) {
    const std::optional<store::JobState> state = store::JobStateFromString(*name);
    Require(state && store::IsTerminal(*state), "status",
            "must be done, failed or cancelled: a queued or running job is never pruned (got \"" +
                *name + "\")");
    request.filter.state = state;
  }
  request.filter.kind = ReadKind(reader);
  if (reader.Has("dry_run")) {
    const json& value = reader.Value("dry_run");
    Require(value.is_boolean(), "dry_run", "must be true or false");
    request.dry_run = value.get<bool>();
  }
  if (const std::optional<std::int64_t> limit = reader.OptionalInteger("limit")) {
    Require(*limit >= 1 && *limit <= kMaximumPageSize, "limit",
            "must be from 1 to 1000 (got " + std::to_string(*limit) + ")");
    request.filter.limit = static_cast<int>(*limit);
  }
  reader.Finish();
  return request;
}

std::string ReadBackupBody(const json& body) {
  RequireObject(body, "body");
  JsonObjectReader reader(body, "");
  std::string file = reader.String("file");
  reader.Finish();
  Require(file.size() <= 4096, "file",
          "must be at most 4096 bytes (got " + std::to_string(file.size()) + ")");
  Require(!file.empty() && file.front() == '/', "file",
          "must be an absolute path on the daemon's machine (got \"" + file + "\")");
  return file;
}

}  // namespace foid::server
