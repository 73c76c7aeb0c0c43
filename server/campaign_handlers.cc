// The campaign methods of foidd (docs/service.md "Campaigns on a rig"): campaign_start,
// campaign_add and campaign_show. A campaign on a rig is a list of ordinary campaign jobs
// (store/stored_campaigns.h), one per step: step 0 is `campaign start`'s spec as sent; step k
// is that spec with "data" holding what the rig measured in rounds 1 … k. Each job runs on a
// worker like any other (core's RunCampaignJob: the same rounds as the simulated campaign), so
// foidd only validates, copies the data and writes two rows: start and add on the admission
// thread, as submit (an add parses the last step's spec and result, each up to 16 MiB, and
// commits a spec as large), show on the request front, since it reads status rows only.

#include <string>
#include <vector>

#include "core/invalid_argument.h"
#include "core/job/data_section.h"
#include "core/job/job_result.h"
#include "core/job/job_spec.h"
#include "core/job/json_reader.h"
#include "core/job/json_text.h"
#include "proto/wire_messages.h"
#include "server/request_handlers.h"
#include "server/scheduler.h"
#include "server/store/job_state.h"

namespace foid::server {
namespace {

using nlohmann::json;
using transport::ReplyStatus;

// Campaign ids are job ids (16 hex characters); anything much longer is not one.
constexpr std::size_t kMaximumCampaignIdBytes = 64;

std::string ReadCampaignId(JsonObjectReader& reader) {
  std::string id = reader.String("campaign");
  Require(!id.empty() && id.size() <= kMaximumCampaignIdBytes, "campaign",
          "must be a campaign id (as `foid campaign start` printed it)");
  return id;
}

// What `campaign start` takes: a campaign spec for a rig, without data of its own.
void RequireRigCampaignStart(const json& spec) {
  RequireObject(spec, "body");
  Require(spec.contains("kind") && spec["kind"] == "campaign", "kind",
          "campaign start takes a campaign spec (\"kind\": \"campaign\")");
  Require(!spec.contains("plant"), "plant",
          "a campaign on a rig has no simulated plant (the rig is the plant): remove plant, and "
          "plant_ora, simulation and campaign.seed with it; `foid run` or `foid submit` runs the "
          "simulated campaign");
  Require(!spec.contains("data"), "data",
          "campaign start designs round 1 from campaign.guess; the rig's data of each round come "
          "with `foid campaign add`");
}

// Reads one array of the added data, which must hold the `samples` of the round played.
const json& RoundArray(const json& data, const char* name, std::size_t samples, int round) {
  const std::string field = std::string("data.") + name;
  Require(data.contains(name) && data[name].is_array(), field, "must be an array of numbers");
  const json& values = data[name];
  Require(values.size() == samples, field,
          "must hold the " + std::to_string(samples) + " samples of round " +
              std::to_string(round) + "'s signal, lead-in included (got " +
              std::to_string(values.size()) + ")");
  return values;
}

json StepReply(const std::string& campaign, const store::JobRecord& job, int round, bool duplicate) {
  return {{"campaign", campaign},
          {"job", job.id},
          {"state", store::ToString(job.state)},
          {"round", round},
          {"duplicate", duplicate}};
}

// The round the step that `job_id` is (0 start, k after round k's data) designs: step + 1.
int RoundOfStep(const std::vector<std::string>& steps, const std::string& job_id) {
  for (std::size_t step = 0; step < steps.size(); ++step)
    if (steps[step] == job_id) return static_cast<int>(step) + 1;
  return 0;
}

}  // namespace

RequestHandlers::Outcome RequestHandlers::CampaignStarted(const store::JobRecord& earlier,
                                                          store::JobStore& store) {
  // The reply was lost, or foidd stopped between the job and its step row.
  Require(earlier.kind == JobKind::kCampaign, "request_id",
          "was used by a " + std::string(ToString(earlier.kind)) + " job, not a campaign");
  store.campaigns().AddStep(earlier.id, 0, earlier.id);
  return {ReplyStatus::kOk, StepReply(earlier.id, earlier, 1, true)};
}

RequestHandlers::Outcome RequestHandlers::CampaignStart(const transport::RequestMessage& request,
                                                        const json& body) {
  // A resend of a stored start never comes here: Answer gave it CampaignStarted's reply.
  store::JobStore& store = *admitting_store_;
  RequireRigCampaignStart(body);
  const store::NewJob job = AdmitJob(body, request.request_id, request.client_id, policy_);
  const store::SubmitOutcome submitted = store.jobs().Submit(job);
  store.campaigns().AddStep(submitted.job.id, 0, submitted.job.id);
  publish_event_({submitted.job.id, "queued", 0.0, ""});
  scheduler_.Notify();
  return {ReplyStatus::kOk, StepReply(submitted.job.id, submitted.job, 1, false)};
}

RequestHandlers::Outcome RequestHandlers::CampaignAdd(const transport::RequestMessage& request,
                                                      const json& body) {
  store::JobStore& store = *admitting_store_;
  RequireObject(body, "body");
  JsonObjectReader reader(body, "");
  const std::string campaign = ReadCampaignId(reader);
  reader.Accept("data");
  reader.Finish();
  std::vector<std::string> steps = store.campaigns().Steps(campaign);
  if (steps.empty())
    return {ReplyStatus::kNotFound, ErrorDocument("campaign", "no campaign has the id " + campaign)};
  // A resend of a stored add: answered before a stored document is read.
  if (std::optional<store::JobRecord> earlier =
          store.jobs().FindByRequestId(request.request_id, /*with_documents=*/false)) {
    const int round = RoundOfStep(steps, earlier->id);
    Require(round > 0, "request_id", "was used by job " + earlier->id + ", not by this campaign");
    return {ReplyStatus::kOk, StepReply(campaign, *earlier, round, true)};
  }
  const int step = static_cast<int>(steps.size());  // the step this add makes
  const std::string& last_id = steps.back();
  const std::optional<store::JobRecord> last = store.jobs().Find(last_id);
  Require(last.has_value(), "campaign",
          "its step " + std::to_string(step - 1) + " (job " + last_id +
              ") was pruned: the campaign cannot go on");
  if (!store::IsTerminal(last->state)) {
    return {ReplyStatus::kUnavailable,
            ErrorDocument("campaign", "round " + std::to_string(step) + " is still being designed (job " +
                                          last_id + " is " + store::ToString(last->state) +
                                          "): add its data once `foid wait " + last_id + "` ends")};
  }
  Require(last->state == store::JobState::kDone, "campaign",
          "its step " + std::to_string(step - 1) + " (job " + last_id + ") " +
              store::ToString(last->state) + ": the campaign cannot go on (" + last->error_json + ")");
  const JobResult result = JobResultFromJson(json::parse(last->result_json));
  const auto& computed = std::get<CampaignResult>(*result.result);
  Require(computed.next.has_value(), "campaign",
          "has ended after round " + std::to_string(computed.totals.rounds) + " (" +
              computed.totals.stopped + "): there is no round to add data to");
  const result::CampaignNextRound& next = *computed.next;

  Require(body.contains("data") && body["data"].is_object(), "data",
          "must be {\"u\": [...], \"y\": [...]} (optionally \"t\"), what the rig measured");
  const json& data = body["data"];
  for (const auto& [key, value] : data.items())
    Require(key == "u" || key == "y" || key == "t", "data." + key, "is not a data field (u, y, t)");
  const std::size_t samples = next.signal.u ? next.signal.u->size() : 0;
  const json& u = RoundArray(data, "u", samples, next.round);
  const json& y = RoundArray(data, "y", samples, next.round);
  json spec = json::parse(last->spec_json);
  if (data.contains("t")) {
    const JobSpec parsed = ParseJobSpec(spec);  // its sampling_time, with the default
    const json& t = RoundArray(data, "t", samples, next.round);
    std::vector<double> times;
    for (std::size_t k = 0; k < t.size(); ++k)
      times.push_back(ReadFiniteNumber(t[k], "data.t[" + std::to_string(k) + "]"));
    RequireSampleTimes(times, parsed.sampling_period_s);
  }
  // The record so far and this round's samples; each round's t are checked above, not kept
  // (they restart at every round).
  json& record = spec["data"];
  if (!record.is_object()) record = {{"u", json::array()}, {"y", json::array()}};
  for (const json& value : u) record["u"].push_back(value);
  for (const json& value : y) record["y"].push_back(value);
  // The step's spec is stored and sent to a worker as one document: no larger than a spec a
  // client may submit.
  const std::string text = DumpJson(spec);
  Require(text.size() <= transport::kMaxBodyBytes, "data",
          "the campaign's record after round " + std::to_string(next.round) + " would make a spec of " +
              std::to_string(text.size()) + " bytes, over the 16 MiB a job spec may have");
  const store::NewJob job = AdmitJob(spec, request.request_id, request.client_id, policy_);
  const store::SubmitOutcome submitted = store.jobs().Submit(job);
  if (!store.campaigns().AddStep(campaign, step, submitted.job.id)) {
    // Adds are admitted one at a time on one thread and one foidd holds the file (the
    // database lock), so the step is free; checked all the same, as the row is what counts.
    store.jobs().Cancel(submitted.job.id);
    throw InvalidArgument("campaign", "round " + std::to_string(next.round) +
                                          "'s data were added by another request");
  }
  publish_event_({submitted.job.id, "queued", 0.0, ""});
  scheduler_.Notify();
  return {ReplyStatus::kOk, StepReply(campaign, submitted.job, next.round + 1, false)};
}

RequestHandlers::Outcome RequestHandlers::CampaignShow(const transport::RequestMessage&,
                                                       const json& body) {
  // On the request front: it reads the step rows and each step's status row (FindStatus, no
  // spec or result), at most campaign.rounds + 1 ≤ 51 indexed lookups whatever the record's
  // size. The table itself is the latest done step's result, which `foid campaign show`
  // fetches with `result`, in pages, as any result.
  RequireObject(body, "body");
  JsonObjectReader reader(body, "");
  const std::string campaign = ReadCampaignId(reader);
  reader.Finish();
  const std::vector<std::string> steps = store_.campaigns().Steps(campaign);
  if (steps.empty())
    return {ReplyStatus::kNotFound, ErrorDocument("campaign", "no campaign has the id " + campaign)};
  json rows = json::array();
  json latest_done = nullptr;
  for (std::size_t step = 0; step < steps.size(); ++step) {
    const std::optional<store::JobRecord> job = store_.jobs().FindStatus(steps[step]);
    const std::string state = job ? store::ToString(job->state) : "pruned";
    rows.push_back({{"step", step}, {"job", steps[step]}, {"state", state}});
    if (job && job->state == store::JobState::kDone) latest_done = steps[step];
  }
  return {ReplyStatus::kOk, {{"campaign", campaign}, {"steps", rows}, {"latest_done", latest_done}}};
}

}  // namespace foid::server
