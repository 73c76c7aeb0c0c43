#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "proto/wire_messages.h"
#include "server/admission_queue.h"
#include "server/job_admission.h"
#include "server/recent_replies.h"
#include "server/store/job_store.h"

namespace foid::server {

class Scheduler;

/// What `health` reports about the daemon itself.
struct DaemonIdentity {
  std::string daemon_id;
  std::string database_path;
  std::string host;
  std::uint32_t domain_id = 0;
  double started_at = 0;  ///< unix seconds
};

/// The service's methods as data: a name → handler table (submit, status, result, list,
/// query, cancel, health, prune, backup, find_requests, campaign_start, campaign_add,
/// campaign_show). Handle never throws: every failure becomes a reply status with an error
/// that names the field and the rule, so nothing thrown crosses DDS.
///
/// Runs on the request front's thread with that thread's own store connection. Given
/// `send_later`, the methods that parse and commit a spec of up to 16 MiB (submit,
/// campaign_start, campaign_add: AdmittedMethod) run on an AdmissionQueue of their own (with a
/// store connection of its own) and their replies are sent through it; without, in Handle.
class RequestHandlers {
 public:
  using SendReply = std::function<void(const transport::ReplyMessage&)>;

  RequestHandlers(store::JobStore& store, Scheduler& scheduler, AdmissionPolicy policy,
                  DaemonIdentity identity,
                  std::function<void(const transport::JobEventMessage&)> publish_event,
                  SendReply send_later = nullptr);
  ~RequestHandlers();

  /// Given, a spread experiment's units are shared with peers at admission: the planner returns
  /// the parts for a job of this many units (server/spread_plan.h). Set before serving.
  using PartPlanner = std::function<std::vector<store::NewPart>(std::size_t unit_count)>;
  void SetPartPlanner(PartPlanner planner) { plan_parts_ = std::move(planner); }
  /// Given, `health` lists the peers a spread experiment would be shared with now
  /// (daemon.peers): what a user or a test waits on before spreading.
  using PeerView = std::function<std::vector<std::string>()>;
  void SetPeerView(PeerView view) { peer_view_ = std::move(view); }

  /// The reply, or nullopt when it will come through `send_later` (a request queued for
  /// admission, or a resend of one in admission). A submit or campaign_start whose request id
  /// the store knows is answered at once, before its body is read; a resend of a request
  /// refused lately gets the same reply at once (RecentReplies).
  std::optional<transport::ReplyMessage> Handle(transport::RequestMessage request);

  /// Whether `method` runs on the admission thread (given `send_later`): submit,
  /// campaign_start and campaign_add each parse a body and stored documents of up to 16 MiB
  /// and commit a job. campaign_show reads status rows only and stays on the request front.
  static bool AdmittedMethod(const std::string& method);

 private:
  struct Outcome {
    transport::ReplyStatus status = transport::ReplyStatus::kOk;
    nlohmann::json body;
  };
  // `store` is the calling thread's connection (the request front's, or the admission
  // queue's: the admitted methods use admitting_store_, which is that one).
  transport::ReplyMessage Answer(const transport::RequestMessage& request,
                                 store::JobStore& store);
  // The reply to a resend of `original`'s request, found in `store` by its request id before
  // the body is read (its outcome is fixed); nullopt for a method whose reply needs the body.
  std::optional<Outcome> AnswerFromStore(const transport::RequestMessage& request,
                                         store::JobStore& store);

  using Handler = Outcome (RequestHandlers::*)(const transport::RequestMessage&,
                                               const nlohmann::json&);

  Outcome Submit(const transport::RequestMessage& request, const nlohmann::json& body);
  Outcome Status(const transport::RequestMessage& request, const nlohmann::json& body);
  Outcome Result(const transport::RequestMessage& request, const nlohmann::json& body);
  Outcome List(const transport::RequestMessage& request, const nlohmann::json& body);
  Outcome Query(const transport::RequestMessage& request, const nlohmann::json& body);
  Outcome Cancel(const transport::RequestMessage& request, const nlohmann::json& body);
  Outcome Health(const transport::RequestMessage& request, const nlohmann::json& body);
  /// Removes finished jobs by age, state and kind, or lists them (a dry run; request_decoder.h,
  /// ReadPruneBody). server/maintenance_handlers.cc.
  Outcome Prune(const transport::RequestMessage& request, const nlohmann::json& body);
  /// Copies the database into a new file on this machine (store/database_backup.h).
  Outcome Backup(const transport::RequestMessage& request, const nlohmann::json& body);
  /// {"request_ids": [...]} → {"jobs": [{"request_id", "job", "state"}]}: which of these
  /// requests this daemon holds (a restarting peer asks, server/peer_reconcile.h).
  Outcome FindRequests(const transport::RequestMessage& request, const nlohmann::json& body);
  /// Campaigns on a rig (server/campaign_handlers.cc): campaign_start stores a campaign and its
  /// step-0 job, which designs round 1; campaign_add {"campaign", "data"} stores the job of the
  /// next step, the record so far with this round's data; campaign_show {"campaign"} lists the
  /// steps and the latest done one, whose result is the campaign's table. Start and add run
  /// on the admission thread (admitting_store_), show on the request front (store_).
  Outcome CampaignStart(const transport::RequestMessage& request, const nlohmann::json& body);
  Outcome CampaignAdd(const transport::RequestMessage& request, const nlohmann::json& body);
  Outcome CampaignShow(const transport::RequestMessage& request, const nlohmann::json& body);
  /// A resend of the campaign_start that stored `earlier`: the same campaign, its step row
  /// written if foidd stopped before it was.
  Outcome CampaignStarted(const store::JobRecord& earlier, store::JobStore& store);

  store::JobStore& store_;
  Scheduler& scheduler_;
  AdmissionPolicy policy_;
  DaemonIdentity identity_;
  std::function<void(const transport::JobEventMessage&)> publish_event_;
  std::map<std::string, Handler> handlers_;
  PartPlanner plan_parts_;
  PeerView peer_view_;
  RecentReplies recent_errors_;
  RecentReplies recent_upkeep_{16};  // prune's and backup's replies: a resend gets the first
  std::optional<store::JobStore> admission_store_;  // the admission thread's connection
  store::JobStore* admitting_store_;                 // admission_store_ if set, else &store_
  std::unique_ptr<AdmissionQueue> admission_;        // last: its thread uses the members above
};

}  // namespace foid::server
