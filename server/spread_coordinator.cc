#include "server/spread_coordinator.h"

#include <algorithm>
#include <cstdint>

#include "core/job/json_text.h"
#include "proto/result_paging.h"
#include "proto/uuid.h"
#include "server/log/logger.h"
#include "server/spread_plan.h"
#include "server/store/job_state.h"
#include "server/store/unix_time.h"

namespace foid::server {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using transport::ReplyStatus;

constexpr std::chrono::milliseconds kRoundInterval(250);
// After a (re)start, peers' announcements take a moment to arrive: a part's peer missing from
// the directory counts as lost only after this (the liveliness lease is 3 s, proto/qos.h).
constexpr std::chrono::seconds kDiscoveryGrace(3);
constexpr std::chrono::milliseconds kCallTimeout(3000), kResend(500);
// A part's result is the raw outputs of its units: bounded like any stored result document.
constexpr std::int64_t kMaxPartResultBytes = std::int64_t{1} << 30;

// `object[key]`, or null when `object` is not an object or lacks it: a peer's reply is read
// through this, since operator[] of a const json is undefined for a missing key.
const json& Member(const json& object, const char* key) {
  static const json kNone;
  if (!object.is_object()) return kNone;
  const auto found = object.find(key);
  return found == object.end() ? kNone : *found;
}

json ParseReplyBody(const transport::ReplyMessage& reply) {
  return json::parse(reply.body, nullptr, /*allow_exceptions=*/false);
}

}  // namespace

SpreadCoordinator::SpreadCoordinator(const std::string& database_path,
                                     const transport::Participant& participant,
                                     std::string self_id, Scheduler& scheduler,
                                     JobEventSink events)
    : store_(store::JobStore::Open(database_path)),
      participant_(participant),
      self_id_(std::move(self_id)),
      scheduler_(scheduler),
      events_(std::move(events)),
      directory_(participant),
      started_(Clock::now()) {}

SpreadCoordinator::~SpreadCoordinator() { Stop(); }

void SpreadCoordinator::Start() { thread_ = std::thread([this] { Run(); }); }

void SpreadCoordinator::Stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
  client_.reset();
}

std::vector<transport::DaemonAnnouncementMessage> SpreadCoordinator::LivePeers() const {
  std::lock_guard lock(mutex_);
  return live_peers_;
}

void SpreadCoordinator::Run() {
  while (true) {
    {
      std::unique_lock lock(mutex_);
      if (wake_.wait_for(lock, kRoundInterval, [this] { return stopping_; })) return;
    }
    try {
      Round();
    } catch (const std::exception& error) {
      // A store or DDS hiccup: the parts stay recorded, and the next round tries again.
      Log(LogLevel::kWarning, "spread_round_failed",
          std::string("spread: ") + error.what() + " (retried)", {{"error", error.what()}});
    }
  }
}

void SpreadCoordinator::Round() {
  std::vector<transport::DaemonAnnouncementMessage> peers;
  std::vector<std::string> live;
  for (transport::DaemonAnnouncementMessage& daemon : directory_.Live()) {
    if (daemon.id == self_id_) continue;
    live.push_back(daemon.id);
    // Identical tables need identical code: only peers of this version take parts.
    if (daemon.version == FOID_VERSION) peers.push_back(std::move(daemon));
  }
  {
    std::lock_guard lock(mutex_);
    live_peers_ = std::move(peers);
  }
  const std::vector<store::PartRecord> parts = store_.parts().Placed();
  const std::vector<store::PartRecord> stale = store_.parts().Stale();
  if (parts.empty() && stale.empty()) {
    client_.reset();
    part_status_.clear();
    ReportProgress(parts);
    return;
  }
  if (!client_) client_.emplace(participant_, "spread-" + self_id_ + "-" + transport::RandomUuid());
  for (const store::PartRecord& part : parts) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
    }
    Drive(part, live);
  }
  CancelStaleCopies(stale, live);
  ReportProgress(parts);
}

void SpreadCoordinator::CancelStaleCopies(const std::vector<store::PartRecord>& stale,
                                          const std::vector<std::string>& live) {
  for (const store::PartRecord& part : stale) {
    if (std::find(live.begin(), live.end(), part.daemon) == live.end()) continue;
    const std::optional<transport::ReplyMessage> reply =
        Ask(part, "cancel", {{"job", part.peer_job}});
    if (!reply) continue;  // asked again next round
    // Cancelled now, finished already, or gone with the peer's database: nothing left to do.
    Log(LogLevel::kInfo, "part_copy_cancelled",
        "job " + part.job_id + ": the copy of part " + std::to_string(part.index) +
            " on daemon " + part.daemon + " (job " + part.peer_job +
            ") is cancelled; the part ran here",
        {{"part", part.index}, {"peer", part.daemon}, {"peer_job", part.peer_job}}, part.job_id);
    store_.parts().SetPeerJob(part.job_id, part.index, "");
  }
}

void SpreadCoordinator::Drive(const store::PartRecord& part, const std::vector<std::string>& live) {
  const std::optional<store::JobRecord> parent = store_.jobs().FindStatus(part.job_id);
  if (!parent) return;
  const bool alive = std::find(live.begin(), live.end(), part.daemon) != live.end();
  if (store::IsTerminal(parent->state)) {
    // Cancelled or failed here: the peer's copy would only hold its workers. Cancelled there
    // now, or (its peer away) kept as a stale copy to cancel when the peer returns.
    if (part.peer_job.empty()) {
      store_.parts().Close(part.job_id, part.index, store::PartState::kCancelled);
    } else if (!alive) {
      store_.parts().TakeBack(part.job_id, part.index);  // its units ended with the parent
    } else if (Ask(part, "cancel", {{"job", part.peer_job}})) {
      store_.parts().Close(part.job_id, part.index, store::PartState::kCancelled);
    }
    return;
  }
  // The parent's time limit covers its parts: counted, like its local units', from when its
  // first unit started here (started_at; after a restart the local units get their full time
  // again, a part not). Failing it cancels the part next round (the terminal branch above).
  if (parent->time_limit_s > 0 && parent->started_at &&
      store::UnixNow() > *parent->started_at + parent->time_limit_s) {
    scheduler_.FailJob(part.job_id,
                       TimeLimitError(parent->time_limit_s,
                                      " (part " + std::to_string(part.index) + " on daemon " +
                                          part.daemon + " had not finished)"));
    return;
  }
  if (!alive) {
    if (Clock::now() - started_ < kDiscoveryGrace) return;
    TakeBack(part, "daemon " + part.daemon + " is not alive");
    return;
  }
  if (part.peer_job.empty()) Submit(part);
  else Poll(part);
}

std::optional<transport::ReplyMessage> SpreadCoordinator::Ask(const store::PartRecord& part,
                                                              const std::string& method,
                                                              const json& body) {
  return client_->Call(transport::RandomUuid(), method, DumpJson(body), kCallTimeout, kResend,
                       part.daemon);
}

void SpreadCoordinator::Submit(const store::PartRecord& part) {
  const std::optional<store::JobRecord> parent = store_.jobs().Find(part.job_id);
  if (!parent) return;
  json units = json::array();
  for (const store::UnitRecord& unit : store_.units().OfJob(part.job_id))
    if (unit.index >= part.first_unit && unit.index < part.first_unit + part.unit_count)
      units.push_back(json::parse(unit.payload_json));
  // Fewer when the parent finished since this round began (StoredJobs::Finish removes its
  // units): the next round closes the part (Drive).
  if (units.size() != static_cast<std::size_t>(part.unit_count)) return;
  json spec = json::parse(parent->spec_json);
  spec["placement"] = {{"part", {{"job", part.job_id},
                                 {"coordinator", self_id_},
                                 {"index", part.index},
                                 {"units", units}}}};
  std::optional<transport::ReplyMessage> reply;
  try {
    reply = client_->Call(PartRequestId(self_id_, part.job_id, part.index), "submit",
                          DumpJson(spec), kCallTimeout, kResend, part.daemon);
  } catch (const transport::NotPermittedError& error) {
    // DDS Security permissions written before daemons submitted parts (foid security init).
    return TakeBack(part, std::string("this daemon may not submit to peers: ") + error.what());
  }
  if (!reply) return;  // resent next round with the same request id
  const json body = ParseReplyBody(*reply);
  if (reply->status != ReplyStatus::kOk || !Member(body, "job").is_string()) {
    TakeBack(part, "daemon " + part.daemon + " refused it (" + reply->error + ")");
    return;
  }
  store_.parts().SetPeerJob(part.job_id, part.index, Member(body, "job").get<std::string>());
  part_status_[{part.job_id, part.index}] = store::ToString(store::JobState::kQueued);
}

void SpreadCoordinator::Poll(const store::PartRecord& part) {
  const std::optional<transport::ReplyMessage> reply =
      Ask(part, "status", {{"job", part.peer_job}});
  if (!reply) return;  // the peer's liveliness decides whether it is lost
  const json status = ParseReplyBody(*reply);
  if (reply->status != ReplyStatus::kOk || !Member(status, "state").is_string()) {
    TakeBack(part, "daemon " + part.daemon + " no longer holds job " + part.peer_job);
    return;
  }
  const std::string state_name = Member(status, "state").get<std::string>();
  const std::optional<store::JobState> state = store::JobStateFromString(state_name);
  if (!state) {
    TakeBack(part, "daemon " + part.daemon + " sent the unknown state \"" + state_name + "\"");
    return;
  }
  if (!store::IsTerminal(*state)) {
    const json& progress_value = Member(status, "progress");
    const double progress = progress_value.is_number() ? progress_value.get<double>() : 0;
    part_status_[{part.job_id, part.index}] =
        state_name + " " + std::to_string(static_cast<int>(progress * 100)) + " %";
    return;
  }
  if (*state != store::JobState::kDone) {
    TakeBack(part, "its copy on daemon " + part.daemon + " ended " + state_name);
    return;
  }
  // The result, page by page as the client fetches it (proto/result_paging.h).
  const transport::FetchedResult fetched = transport::FetchResultPages(
      [&](std::int64_t offset) -> std::optional<json> {
        json request = {{"job", part.peer_job}};
        if (offset > 0) request["offset"] = offset;
        const std::optional<transport::ReplyMessage> page = Ask(part, "result", request);
        if (!page || page->status != ReplyStatus::kOk) return std::nullopt;
        return ParseReplyBody(*page);
      },
      kMaxPartResultBytes);
  switch (fetched.outcome) {
    case transport::FetchedResult::Outcome::kNoReply:
      return;  // fetched again next round
    case transport::FetchedResult::Outcome::kBroken:
      return TakeBack(part, "its result pages from daemon " + part.daemon + " do not fit (" +
                                fetched.rule + ")");
    case transport::FetchedResult::Outcome::kComplete:
      break;
  }
  Record(part, fetched.document);
}

void SpreadCoordinator::Record(const store::PartRecord& part, const json& result) {
  const json& about = Member(result, "part");
  const json& outputs_sent = Member(result, "units");
  const bool shaped = Member(about, "job") == part.job_id && Member(about, "index") == part.index &&
                      outputs_sent.is_array() &&
                      outputs_sent.size() == static_cast<std::size_t>(part.unit_count);
  if (!shaped) return TakeBack(part, "its result from daemon " + part.daemon + " is malformed");
  const std::vector<store::UnitRecord> units = store_.units().OfJob(part.job_id);
  // None when the parent finished since this round began, as in Submit.
  if (units.size() < static_cast<std::size_t>(part.first_unit + part.unit_count)) return;
  // Each output must be of the unit it stands for (RunExperimentBound names its block).
  for (int i = 0; i < part.unit_count; ++i) {
    const json payload = json::parse(units.at(std::size_t(part.first_unit + i)).payload_json);
    const json& output = outputs_sent[std::size_t(i)];
    if (Member(output, "bound_index") != payload["bound_index"] ||
        Member(output, "first_run") != payload["first_run"])
      return TakeBack(part, "its result from daemon " + part.daemon + " names other units");
  }
  std::vector<std::string> outputs;
  for (const json& output : outputs_sent) outputs.push_back(DumpJson(output));
  const bool last = store_.parts().Complete(part.job_id, part.index, outputs);
  part_status_[{part.job_id, part.index}] = store::ToString(store::JobState::kDone);
  if (last) scheduler_.FinishJob(part.job_id);
}

void SpreadCoordinator::TakeBack(const store::PartRecord& part, const std::string& why) {
  store_.parts().TakeBack(part.job_id, part.index);
  const std::string line = "part " + std::to_string(part.index) + " (units " +
                           std::to_string(part.first_unit) + "-" +
                           std::to_string(part.first_unit + part.unit_count - 1) +
                           ") runs here: " + why;
  Log(LogLevel::kWarning, "part_taken_back", "job " + part.job_id + ": " + line,
      {{"part", part.index}, {"peer", part.daemon}, {"reason", why}}, part.job_id);
  part_status_[{part.job_id, part.index}] = "taken back";
  scheduler_.Notify();
}

void SpreadCoordinator::ReportProgress(const std::vector<store::PartRecord>& placed) {
  std::map<std::string, bool> parents;  // job id → has a placed part
  for (const auto& [job_id, message] : messages_) parents[job_id] = false;
  for (const store::PartRecord& part : placed) parents[part.job_id] = true;
  for (const auto& [job_id, has_placed] : parents) {
    const std::optional<store::JobRecord> job = store_.jobs().FindStatus(job_id);
    if (!job || store::IsTerminal(job->state) || !has_placed) {
      // Its parts are over: the scheduler's own "N of M units done" line takes over again.
      if (job && !store::IsTerminal(job->state)) store_.jobs().SetMessage(job_id, "");
      messages_.erase(job_id);
      continue;
    }
    std::string message = std::to_string(job->units_done) + " of " +
                          std::to_string(job->units_total) + " units done";
    for (const store::PartRecord& part : store_.parts().OfJob(job_id)) {
      const auto status = part_status_.find({job_id, part.index});
      const std::string state =
          part.state == store::PartState::kTakenBack ? "taken back, runs here"
          : part.state != store::PartState::kPlaced  ? store::ToString(part.state)
          : status != part_status_.end()             ? status->second
                                                     : "placed";
      message += "; part " + std::to_string(part.index) + " on " + part.daemon + ": " + state;
    }
    std::string& last = messages_[job_id];
    if (message == last) continue;
    last = message;
    store_.jobs().SetMessage(job_id, message);
    if (events_) events_({job_id, store::ToString(job->state), job->progress, message});
  }
}

}  // namespace foid::server
