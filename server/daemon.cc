#include "server/daemon.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "proto/daemon_presence.h"
#include "proto/participant.h"
#include "proto/request_server.h"
#include "proto/uuid.h"
#include "server/log/logger.h"
#include "server/daemon_id.h"
#include "server/fair_request_queue.h"
#include "server/http/http_front.h"
#include "server/metrics/service_metrics.h"
#include "server/peer_reconcile.h"
#include "server/request_handlers.h"
#include "server/retention_sweep.h"
#include "server/scheduler.h"
#include "server/spread_coordinator.h"
#include "server/spread_plan.h"
#include "server/store/database_check.h"
#include "server/store/database_lock.h"
#include "server/store/job_store.h"
#include "server/time_format.h"

namespace foid::server {
namespace {

// Jobs a crash left running go back to the queue; one whose row cannot be written is left
// as it is (and named), so that it cannot keep the daemon from starting.
int RequeueAtStart(store::StoredJobs jobs) {
  std::vector<std::string> refused;
  const int requeued = jobs.RequeueInterrupted(&refused);
  for (const std::string& job : refused)
    Log(LogLevel::kError, "requeue_failed", "could not re-queue the interrupted job " + job, {},
        job);
  return requeued;
}

// The request front's connection, opened only after the file passed the start-up check: a
// damaged file is refused before any connection could migrate or checkpoint into it.
store::JobStore OpenCheckedStore(const std::string& database_path) {
  store::CheckDatabaseAtStart(database_path);
  return store::JobStore::Open(database_path);
}

// --daemon-id as given, else the id kept in the database (the default one of its first start:
// a restart in another container, with another host name, is still the same daemon).
// Every log line names it from here on, the workers' too (FOID_DAEMON_ID, set before the
// participant's threads and the workers start: setenv is safe only while no thread reads the
// environment).
std::string ChosenId(const DaemonOptions& options, store::StoredDaemonId stored) {
  std::string id = options.daemon_id;
  if (id.empty())
    id = stored.Adopt(DefaultDaemonId(options.database_path));
  else
    CheckDaemonId(id);
  Logger::Process().SetDaemonId(id);
  setenv("FOID_DAEMON_ID", id.c_str(), /*overwrite=*/1);
  return id;
}

// How often a changed load is announced at most, and (the request loop's wait) at least.
constexpr std::chrono::milliseconds kAnnounceInterval(250);

// Requests served between two takes from DDS: a request that arrives behind a flood waits for
// at most this many (each a few tenths of a millisecond) before it joins its sender's turn.
constexpr int kServedBetweenTakes = 32;

// How long the request loop may wait for DDS: until the fair queue can serve again, at most
// two announce intervals (so that a changed load is announced).
std::chrono::milliseconds RequestWait(const FairRequestQueue& queue) {
  const std::chrono::milliseconds longest = kAnnounceInterval * 2;
  const std::optional<FairRequestQueue::Clock::duration> ready = queue.ReadyIn();
  if (!ready) return longest;
  return std::min(longest, std::chrono::ceil<std::chrono::milliseconds>(*ready));
}

}  // namespace

// Declaration order is construction order: the lock before any connection, the participant
// before the entities below it, the scheduler (and its workers) before the handlers that use it.
struct Daemon::Parts {
  explicit Parts(const DaemonOptions& options)
      : started(UnixNow()),
        peers_settle_at(std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(
                            static_cast<long long>(options.peer_discovery_s * 1000))),
        lock(options.database_path),
        store(OpenCheckedStore(options.database_path)),
        id(ChosenId(options, store.daemon_id())),
        requeued(RequeueAtStart(store.jobs())),
        participant(options.domain_id, options.security_folder),
        server(participant, id),
        announcer(participant),
        directory(participant),
        scheduler(options.database_path,
                  SchedulerOptions{.pool = WorkerPoolOptions{options.workers,
                                                             options.worker_executable,
                                                             options.worker_memory_limit_mib},
                                   .unit_ended = [this](const TaskOutcome& outcome) {
                                     metrics.UnitEnded(outcome);
                                   }},
                  [this](const transport::JobEventMessage& event) { Publish(event); }),
        spread(options.database_path, participant, id, scheduler,
               [this](const transport::JobEventMessage& event) { Publish(event); }),
        handlers(store, scheduler, options.admission,
                 DaemonIdentity{id, options.database_path, host, options.domain_id.value_or(0), started},
                 [this](const transport::JobEventMessage& event) { Publish(event); },
                 [this](const transport::ReplyMessage& reply) {
                   server.SendReply(reply);
                   metrics.RequestAnswered(reply);
                 }),
        retention(options.retain_days),
        http(StartHttp(options)) {
    handlers.SetPartPlanner([this](std::size_t unit_count) {
      return PlanParts(unit_count, scheduler.workers(), spread.LivePeers());
    });
    handlers.SetPeerView([this] {
      std::vector<std::string> peers;
      for (const transport::DaemonAnnouncementMessage& peer : spread.LivePeers())
        peers.push_back(peer.id);
      return peers;
    });
  }

  void Publish(const transport::JobEventMessage& event) {
    metrics.JobEvent(event);
    try {
      server.PublishJobEvent(event);
    } catch (const std::exception& error) {
      // Events are advisory (status is always in the store): losing one must not fail a job.
      Log(LogLevel::kWarning, "event_publish_failed",
          "could not publish the event of job " + event.job_id + ": " + error.what(),
          {{"error", error.what()}, {"state", event.state}}, event.job_id);
    }
  }

  // The daemons this one sees alive, itself included, sorted; empty until its discovery has
  // had peer_discovery_s to settle (before that its view may lack peers that exist).
  std::vector<std::string> SettledPeerView(std::chrono::steady_clock::time_point now) const {
    if (now < peers_settle_at) return {};
    std::vector<std::string> peers{id};
    for (const transport::DaemonAnnouncementMessage& daemon : directory.Live())
      if (daemon.id != id) peers.push_back(daemon.id);
    std::sort(peers.begin(), peers.end());
    return peers;
  }

  // Announces the load and the peer view if either changed (at most every kAnnounceInterval
  // unless forced). On the request front's thread: it reads that thread's store connection.
  void Announce(bool force) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_announced < kAnnounceInterval) return;
    last_announced = now;
    const store::StateCounts counts = store.jobs().Counts();
    transport::DaemonAnnouncementMessage announcement{
        id, host, scheduler.workers(), counts.queued, counts.running, FOID_VERSION, started,
        SettledPeerView(now)};
    if (!force && announcement.queue_length == announced.queue_length &&
        announcement.running == announced.running && announcement.peers == announced.peers)
      return;
    try {
      announcer.Publish(announcement);
      announced = std::move(announcement);
    } catch (const std::exception& error) {
      // Advisory like events: clients then see the previous load until the next change.
      Log(LogLevel::kWarning, "announce_failed",
          std::string("could not announce the load: ") + error.what(), {{"error", error.what()}});
    }
  }

  // An untargeted submit (a client that does not address daemons) is taken by the live
  // daemon whose id sorts first, so that several daemons do not all admit it.
  bool YieldsUntargetedSubmit() const {
    for (const transport::DaemonAnnouncementMessage& peer : directory.Live())
      if (peer.id < id) return true;
    return false;
  }

  // Off (null) without --http; else serving until the daemon is destroyed, first of its parts.
  std::unique_ptr<HttpFront> StartHttp(const DaemonOptions& options) {
    if (options.http.listen.empty()) return nullptr;
    auto front = std::make_unique<HttpFront>(
        options.http,
        HttpSources{options.database_path, id, host, FOID_VERSION, started, &metrics,
                    [this] { return scheduler.workers(); },
                    [this] { return scheduler.busy_workers(); },
                    [this] { return spread.LivePeers(); }});
    Log(LogLevel::kInfo, "http_serving", "HTTP (metrics and dashboard) on " + front->url(),
        {{"url", front->url()}});
    return front;
  }

  std::string host = HostName();
  double started;
  std::chrono::steady_clock::time_point peers_settle_at;
  ServiceMetrics metrics;  // before everything that feeds it
  store::DatabaseLock lock;
  store::JobStore store;  // the request front's connection
  std::string id;
  int requeued;
  transport::Participant participant;
  transport::RequestServer server;
  transport::DaemonAnnouncer announcer;
  transport::DaemonDirectory directory;  // the peers (and this daemon itself)
  Scheduler scheduler;
  SpreadCoordinator spread;  // before the handlers, whose admission thread plans with it
  RequestHandlers handlers;
  transport::DaemonAnnouncementMessage announced;
  std::chrono::steady_clock::time_point last_announced{};
  FairRequestQueue fair_queue;  // requests taken from DDS, waiting for their sender's turn
  RetentionSweep retention;     // --retain, on the request front's connection
  std::unique_ptr<HttpFront> http;  // last: its threads read the parts above
};

Daemon::Daemon(DaemonOptions options) : parts_(std::make_unique<Parts>(options)) {
  std::string serving = "serving " + options.database_path + " with " +
                        std::to_string(options.workers) + " workers";
  if (options.domain_id) serving += " on DDS domain " + std::to_string(*options.domain_id);
  if (!options.security_folder.empty())
    serving += " with DDS Security (" + options.security_folder + ")";
  Log(LogLevel::kInfo, "serving",
      serving + " as daemon " + parts_->id + " (" + std::to_string(parts_->requeued) +
          " interrupted jobs re-queued)",
      {{"database", options.database_path},
       {"workers", options.workers},
       {"domain", options.domain_id ? nlohmann::json(*options.domain_id) : nlohmann::json()},
       {"security", !options.security_folder.empty()},
       {"requeued", parts_->requeued}});
  parts_->Announce(/*force=*/true);
  // Before anything runs: a copy of a request that a peer already holds is superseded.
  const int superseded = SupersedeCopiesHeldByPeers(
      parts_->store.jobs(), parts_->directory, parts_->participant,
      PeerSelf{parts_->id, parts_->started},
      std::chrono::milliseconds(static_cast<long long>(options.peer_discovery_s * 1000)));
  if (superseded > 0) {
    Log(LogLevel::kInfo, "jobs_superseded",
        std::to_string(superseded) + " jobs superseded by peers' copies",
        {{"count", superseded}});
    parts_->Announce(/*force=*/true);
  }
  parts_->scheduler.Start();
  parts_->spread.Start();
}

Daemon::~Daemon() = default;

// Every request DDS holds is taken at once into the fair queue (so that DDS's own bounded
// reader queue never fills behind a flooder and holds up everyone's writers), then served by
// sender in turn.
void Daemon::Serve(const std::function<void()>& each_turn) {
  while (!stop_requested_.load()) {
    for (transport::RequestMessage& request :
         parts_->server.WaitForRequests(RequestWait(parts_->fair_queue))) {
      if (request.method == "submit" && request.target.empty() && parts_->YieldsUntargetedSubmit())
        continue;
      parts_->fair_queue.Add(std::move(request));
    }
    for (const std::string& notice : parts_->fair_queue.TakeNotices())
      Log(LogLevel::kWarning, "request_flood", notice);
    for (int served = 0; served < kServedBetweenTakes; ++served) {
      std::optional<transport::RequestMessage> request = parts_->fair_queue.Next();
      if (!request) break;
      ServeOne(std::move(*request));
    }
    parts_->Announce(/*force=*/false);
    parts_->retention.Run(parts_->store.jobs(), std::chrono::steady_clock::now());
    if (each_turn) each_turn();
  }
  try {
    parts_->announcer.Withdraw();  // clients stop choosing this daemon at once
  } catch (const std::exception& error) {
    Log(LogLevel::kWarning, "withdraw_failed",
        std::string("could not withdraw the announcement: ") + error.what(),
        {{"error", error.what()}});
  }
  parts_->spread.Stop();
  parts_->scheduler.Stop();
  Log(LogLevel::kInfo, "stopped", "stopped");
}

void Daemon::ServeOne(transport::RequestMessage request) {
  parts_->metrics.RequestTaken(request);
  // nullopt: a submit, campaign_start or campaign_add, answered by the admission queue's thread.
  const std::optional<transport::ReplyMessage> reply = parts_->handlers.Handle(std::move(request));
  if (!reply) return;
  try {
    parts_->server.SendReply(*reply);
    parts_->metrics.RequestAnswered(*reply);
  } catch (const std::exception& error) {
    // The client resends with the same request id; a submit was already committed and its
    // duplicate returns the original job.
    Log(LogLevel::kWarning, "reply_send_failed",
        "could not send the reply to " + reply->request_id + ": " + error.what(),
        {{"request_id", reply->request_id}, {"error", error.what()}});
  }
}

void Daemon::Stop() {
  stop_requested_.store(true);
  try {
    parts_->server.Wake();
  } catch (const std::exception& error) {
    // Serve sees the flag within its 500 ms wait anyway.
    Log(LogLevel::kWarning, "wake_failed",
        std::string("could not wake the request loop: ") + error.what(),
        {{"error", error.what()}});
  }
}

}  // namespace foid::server
