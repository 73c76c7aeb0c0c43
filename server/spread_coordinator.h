#pragma once

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "proto/daemon_presence.h"
#include "proto/request_client.h"
#include "server/scheduler.h"
#include "server/store/job_store.h"

namespace foid::server {

/// The coordinator's side of spread experiments (docs/service.md "Several daemons"). Parts are placed
/// at admission (spread_plan.h) and recorded in the store (job_parts); this thread drives each
/// placed part to its end, over the same request-reply as the client: it submits the part to
/// its peer (request id PartRequestId, so a resend never makes a second copy), polls its
/// status, fetches its result page by page, and records the outputs as the parent's units
/// (StoredUnits::Complete), so the scheduler merges them with MergeJobUnits like local ones. A part
/// whose peer is not alive (its lease lapsed, or it withdrew) or that the peer refused, failed
/// or lost is taken back and run by this daemon's workers; its copy there is cancelled when
/// that peer is alive again, and is never read. A parent that ends (cancelled, failed)
/// cancels its parts.
///
/// Owns a JobStore connection and a DaemonDirectory of its own; its RequestClient exists only
/// while parts are placed (a reply reader receives every reply on the domain).
class SpreadCoordinator {
 public:
  SpreadCoordinator(const std::string& database_path, const transport::Participant& participant,
                    std::string self_id, Scheduler& scheduler, JobEventSink events);
  ~SpreadCoordinator();  ///< Stop().
  SpreadCoordinator(const SpreadCoordinator&) = delete;
  SpreadCoordinator& operator=(const SpreadCoordinator&) = delete;

  void Start();
  void Stop();
  /// The live peers of this daemon's version as last seen (thread-safe; for admission).
  std::vector<transport::DaemonAnnouncementMessage> LivePeers() const;

 private:
  using PartKey = std::pair<std::string, int>;
  void Run();
  void Round();
  void Drive(const store::PartRecord& part, const std::vector<std::string>& live);
  void Submit(const store::PartRecord& part);
  void Poll(const store::PartRecord& part);
  void Record(const store::PartRecord& part, const nlohmann::json& result);
  void TakeBack(const store::PartRecord& part, const std::string& why);
  void CancelStaleCopies(const std::vector<store::PartRecord>& stale,
                         const std::vector<std::string>& live);
  void ReportProgress(const std::vector<store::PartRecord>& parts);
  std::optional<transport::ReplyMessage> Ask(const store::PartRecord& part,
                                             const std::string& method,
                                             const nlohmann::json& body);

  store::JobStore store_;
  const transport::Participant& participant_;
  std::string self_id_;
  Scheduler& scheduler_;
  JobEventSink events_;
  transport::DaemonDirectory directory_;
  std::optional<transport::RequestClient> client_;
  std::chrono::steady_clock::time_point started_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::vector<transport::DaemonAnnouncementMessage> live_peers_;

  // Thread only: the latest status line of each part, and each parent's last message.
  std::map<PartKey, std::string> part_status_;
  std::map<std::string, std::string> messages_;
  std::thread thread_;
};

}  // namespace foid::server
