#include "server/request_handlers.h"

#include <algorithm>
#include <exception>
#include <unistd.h>

#include "core/invalid_argument.h"
#include "core/job/job_spec.h"
#include "core/job/json_reader.h"
#include "core/job/json_text.h"
#include "server/job_views.h"
#include "server/query_page.h"
#include "server/result_pages.h"
#include "server/request_decoder.h"
#include "server/scheduler.h"
#include "server/store/job_state.h"
#include "server/time_format.h"

namespace foid::server {
namespace {

using nlohmann::json;
using transport::ReplyStatus;

json SubmitReply(const store::JobRecord& job, bool duplicate) {
  return {{"job", job.id},
          {"state", store::ToString(job.state)},
          {"duplicate", duplicate},
          {"units", job.units_total}};
}

}  // namespace

RequestHandlers::RequestHandlers(store::JobStore& store, Scheduler& scheduler,
                                 AdmissionPolicy policy, DaemonIdentity identity,
                                 std::function<void(const transport::JobEventMessage&)> publish_event,
                                 SendReply send_later)
    : store_(store),
      scheduler_(scheduler),
      policy_(policy),
      identity_(std::move(identity)),
      publish_event_(std::move(publish_event)),
      handlers_{{"submit", &RequestHandlers::Submit}, {"status", &RequestHandlers::Status},
                {"result", &RequestHandlers::Result}, {"list", &RequestHandlers::List},
                {"query", &RequestHandlers::Query},   {"cancel", &RequestHandlers::Cancel},
                {"health", &RequestHandlers::Health}, {"prune", &RequestHandlers::Prune},
                {"backup", &RequestHandlers::Backup},
                {"find_requests", &RequestHandlers::FindRequests},
                {"campaign_start", &RequestHandlers::CampaignStart},
                {"campaign_add", &RequestHandlers::CampaignAdd},
                {"campaign_show", &RequestHandlers::CampaignShow}},
      admitting_store_(&store_) {
  if (!send_later) return;
  admission_store_.emplace(store::JobStore::Open(identity_.database_path));
  admitting_store_ = &*admission_store_;
  admission_ = std::make_unique<AdmissionQueue>(
      [this](const transport::RequestMessage& request) {
        transport::ReplyMessage reply = Answer(request, *admitting_store_);
        recent_errors_.Remember(reply);
        return reply;
      },
      std::move(send_later));
}

RequestHandlers::~RequestHandlers() = default;

bool RequestHandlers::AdmittedMethod(const std::string& method) {
  return method == "submit" || method == "campaign_start" || method == "campaign_add";
}

std::optional<transport::ReplyMessage> RequestHandlers::Handle(
    transport::RequestMessage request) {
  if (transport::IsControlMethod(request.method) && !request.on_control_topic) {
    // Under DDS Security only the permissions of a submitter allow publishing on the control
    // topic; a viewer writing a submit on the request topic must not get around them.
    const std::string rule =
        std::string("submit, cancel, prune, backup, campaign_start and campaign_add are "
                    "accepted only on the ") +
        transport::kControlTopic + " topic";
    return transport::ReplyMessage{request.request_id, request.client_id,
                                   ReplyStatus::kNotPermitted, "method: " + rule,
                                   DumpJson(ErrorDocument("method", rule)), /*daemon=*/""};
  }
  if (std::optional<transport::ReplyMessage> earlier =
          recent_errors_.Find(request.request_id, request.client_id))
    return earlier;
  if (admission_ && AdmittedMethod(request.method) && !request.request_id.empty()) {
    try {
      // A resend of an admitted submit or campaign_start: answered here, in one indexed
      // lookup and without its body. A campaign_add's reply names the campaign of its body:
      // the admission thread answers its resend, before reading any stored document.
      if (request.method != "campaign_add" &&
          store_.jobs().FindByRequestId(request.request_id, /*with_documents=*/false))
        return Answer(request, store_);
    } catch (const std::exception&) {
      // The admission thread answers it, with the store's own error if it persists.
    }
    // Unanswered unless queued: a duplicate gets its original's reply, and a request that
    // found the queue full comes back with its client's resend.
    admission_->Enqueue(std::move(request));
    return std::nullopt;
  }
  if (request.method == "prune" || request.method == "backup") {
    // A batch or a copy can outlast the client's 1 s resend interval: the resend must get
    // this reply, not run again.
    if (std::optional<transport::ReplyMessage> earlier =
            recent_upkeep_.Find(request.request_id, request.client_id))
      return earlier;
    transport::ReplyMessage reply = Answer(request, store_);
    recent_upkeep_.RememberAnyStatus(reply);
    return reply;
  }
  transport::ReplyMessage reply = Answer(request, store_);
  recent_errors_.Remember(reply);
  return reply;
}

transport::ReplyMessage RequestHandlers::Answer(const transport::RequestMessage& request,
                                                store::JobStore& store) {
  transport::ReplyMessage reply;
  reply.request_id = request.request_id;
  reply.client_id = request.client_id;
  Outcome outcome;
  try {
    const auto handler = handlers_.find(request.method);
    Require(handler != handlers_.end(), "method",
            "must be submit, status, result, list, query, cancel, health, prune, backup, "
            "find_requests, campaign_start, campaign_add or campaign_show (got \"" +
                request.method + "\")");
    if (std::optional<Outcome> resent = AnswerFromStore(request, store)) {
      outcome = std::move(*resent);
    } else {
      const json body = DecodeRequestBody(request);
      outcome = (this->*handler->second)(request, body);
    }
  } catch (const InvalidArgument& error) {
    outcome = {ReplyStatus::kInvalidRequest, ErrorDocument(error.field(), error.rule())};
  } catch (const std::exception& error) {
    outcome = {ReplyStatus::kInternalError, ErrorDocument("daemon", error.what())};
  } catch (...) {
    outcome = {ReplyStatus::kInternalError, ErrorDocument("daemon", "unknown exception")};
  }
  reply.status = outcome.status;
  try {
    if (outcome.status != ReplyStatus::kOk && outcome.body.contains("error") &&
        outcome.body["error"].is_object()) {
      const json& error = outcome.body["error"];
      reply.error = error.value("field", "") + ": " + error.value("rule", "");
      // A rule may quote a JSON string holding \u0000, which a DDS string cannot carry.
      std::replace(reply.error.begin(), reply.error.end(), '\0', '?');
    }
    reply.body = DumpJson(outcome.body);  // never throws on bad UTF-8 quoted in an error
  } catch (const std::exception& error) {  // std::bad_alloc for a huge document
    reply.status = ReplyStatus::kInternalError;
    reply.error = std::string("daemon: the reply could not be encoded: ") + error.what();
    reply.body = DumpJson(ErrorDocument("daemon", "the reply could not be encoded"));
  }
  return reply;
}

std::optional<RequestHandlers::Outcome> RequestHandlers::AnswerFromStore(
    const transport::RequestMessage& request, store::JobStore& store) {
  // A resend (the client repeats a request every second until answered) is answered from the
  // store before its body is read: its outcome is fixed, and reading a large spec again would
  // only hold up the requests behind it.
  if (request.method != "submit" && request.method != "campaign_start") return std::nullopt;
  const std::optional<store::JobRecord> original =
      store.jobs().FindByRequestId(request.request_id, /*with_documents=*/false);
  if (!original) return std::nullopt;
  if (request.method == "campaign_start") return CampaignStarted(*original, store);
  return Outcome{ReplyStatus::kOk, SubmitReply(*original, true)};
}

namespace {

// An identify job may name a finished simulate job as its data ("data_from": JOB_ID): the
// daemon copies that job's u and y into the spec, so the stored spec is self-contained and
// runs the same way as `foid run` would with that data inline.
json ResolveDataFrom(store::JobStore& store, const json& submitted) {
  Require(submitted["data_from"].is_string(), "data_from", "must be the id of a simulate job");
  Require(!submitted.contains("data"), "data_from", "give data or data_from, not both");
  const std::string source_id = submitted["data_from"].get<std::string>();
  const std::optional<store::JobRecord> source = store.jobs().Find(source_id);
  Require(source.has_value(), "data_from", "no job has the id " + source_id);
  const std::string source_kind = ToString(source->kind);
  Require(source->kind == JobKind::kSimulate && source->state == store::JobState::kDone,
          "data_from",
          "must name a simulate job that is done (" + source_id + " is " +
              (source_kind.find_first_of("aeiou") == 0 ? "an " : "a ") + source_kind + " job, " +
              store::ToString(source->state) + ")");
  const json simulation = json::parse(source->result_json)["result"]["simulation"];
  json spec = submitted;
  spec.erase("data_from");
  spec["data"] = {{"u", simulation["u"]}, {"y", simulation["y"]}};
  return spec;
}

}  // namespace

RequestHandlers::Outcome RequestHandlers::Submit(const transport::RequestMessage& request,
                                                 const json& body) {
  // Only a spec that names its data is rebuilt; any other is admitted as parsed, not copied.
  const bool names_data = body.is_object() && body.contains("data_from");
  store::JobStore& store = *admitting_store_;
  store::NewJob job =
      names_data ? AdmitJob(ResolveDataFrom(store, body), request.request_id, request.client_id,
                            policy_)
                 : AdmitJob(body, request.request_id, request.client_id, policy_);
  // Valid by now (AdmitJob parsed it): "placement": {"spread": true} asks for peers' help.
  const json* placement = body.contains("placement") ? &body["placement"] : nullptr;
  if (plan_parts_ && placement && placement->value("spread", false))
    job.parts = plan_parts_(job.units.size());
  const store::SubmitOutcome submitted = store.jobs().Submit(job);
  // Acknowledged only now: Submit returns after the commit (synchronous=FULL).
  if (!submitted.duplicate) {
    publish_event_({submitted.job.id, "queued", 0.0, ""});
    scheduler_.Notify();
  }
  return {ReplyStatus::kOk, SubmitReply(submitted.job, submitted.duplicate)};
}

RequestHandlers::Outcome RequestHandlers::Status(const transport::RequestMessage&,
                                                 const json& body) {
  const std::string job_id = ReadJobId(body);
  const std::optional<store::JobRecord> job = store_.jobs().FindStatus(job_id);
  if (!job) return {ReplyStatus::kNotFound, ErrorDocument("job", "no job has the id " + job_id)};
  return {ReplyStatus::kOk, JobStatusJson(*job)};
}

RequestHandlers::Outcome RequestHandlers::Result(const transport::RequestMessage&,
                                                 const json& body) {
  const auto [job_id, offset] = ReadResultBody(body);
  const std::optional<store::JobRecord> job = store_.jobs().FindStatus(job_id);
  if (!job) return {ReplyStatus::kNotFound, ErrorDocument("job", "no job has the id " + job_id)};
  if (!store::IsTerminal(job->state)) {
    json pending = ErrorDocument("job", std::string("has not finished (it is ") +
                                        store::ToString(job->state) + ")");
    pending["status"] = JobStatusJson(*job);
    return {ReplyStatus::kUnavailable, pending};
  }
  return {job->state == store::JobState::kDone ? ReplyStatus::kOk : ReplyStatus::kJobFailed,
          ResultReplyBody(store_.documents(), *job, offset)};
}

RequestHandlers::Outcome RequestHandlers::List(const transport::RequestMessage&,
                                               const json& body) {
  const JobQuery query = ReadListBody(body);
  return {ReplyStatus::kOk,
          JobPage(store_.jobs().Query(query.filter), store_.jobs().Count(query.filter), query.filter)};
}

RequestHandlers::Outcome RequestHandlers::Query(const transport::RequestMessage&,
                                                const json& body) {
  const JobQuery query = ReadQueryBody(body);
  const std::vector<store::JobRecord> jobs = store_.jobs().Query(query.filter);
  const int total = store_.jobs().Count(query.filter);
  if (!query.include_results) return {ReplyStatus::kOk, JobPage(jobs, total, query.filter)};
  return {ReplyStatus::kOk, JobPageWithResults(store_.documents(), jobs, total, query.filter)};
}

RequestHandlers::Outcome RequestHandlers::Cancel(const transport::RequestMessage&,
                                                 const json& body) {
  const std::string job_id = ReadJobId(body);
  const std::optional<store::JobRecord> before = store_.jobs().FindStatus(job_id);
  if (!before) return {ReplyStatus::kNotFound, ErrorDocument("job", "no job has the id " + job_id)};
  const std::optional<store::JobState> after = store_.jobs().Cancel(job_id);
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
  const store::StateCounts counts = store_.jobs().Counts();
  const double now = UnixNow();
  return {ReplyStatus::kOk,
          {{"daemon",
            {{"id", identity_.daemon_id},
             {"pid", static_cast<long>(getpid())},
             {"host", identity_.host},
             {"version", FOID_VERSION},
             {"domain", identity_.domain_id},
             {"database", identity_.database_path},
             {"started_at", FormatUtc(identity_.started_at)},
             {"uptime_s", now - identity_.started_at},
             {"peers", peer_view_ ? json(peer_view_()) : json::array()}}},
           {"workers", {{"total", scheduler_.workers()}, {"busy", scheduler_.busy_workers()}}},
           {"jobs",
            {{"queued", counts.queued},
             {"running", counts.running},
             {"done", counts.done},
             {"failed", counts.failed},
             {"cancelled", counts.cancelled}}}}};
}

RequestHandlers::Outcome RequestHandlers::FindRequests(const transport::RequestMessage&,
                                                       const json& body) {
  constexpr std::size_t kMaxRequestIds = 1000;  // one indexed lookup each
  Require(body.is_object() && body.contains("request_ids") && body["request_ids"].is_array(),
          "request_ids", "must be an array of request ids");
  const json& ids = body["request_ids"];
  Require(ids.size() <= kMaxRequestIds, "request_ids",
          "must hold at most " + std::to_string(kMaxRequestIds) + " ids (got " +
              std::to_string(ids.size()) + ")");
  json jobs = json::array();
  for (const json& id : ids) {
    Require(id.is_string() && !id.get<std::string>().empty(), "request_ids",
            "must hold non-empty strings");
    if (const std::optional<store::JobRecord> job =
            store_.jobs().FindByRequestId(id.get<std::string>(), /*with_documents=*/false))
      jobs.push_back({{"request_id", job->request_id},
                      {"job", job->id},
                      {"state", store::ToString(job->state)}});
  }
  return {ReplyStatus::kOk, {{"jobs", jobs}}};
}

}  // namespace foid::server
