#include "server/peer_reconcile.h"

#include <map>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "proto/uuid.h"
#include "server/log/logger.h"
#include "server/store/job_state.h"

namespace foid::server {
namespace {

using nlohmann::json;

// request id → job id of this daemon's jobs that have not ended.
std::map<std::string, std::string> UnfinishedRequests(store::StoredJobs jobs) {
  std::map<std::string, std::string> unfinished;
  for (const store::JobState state : {store::JobState::kQueued, store::JobState::kRunning}) {
    store::JobFilter filter;
    filter.state = state;
    filter.limit = jobs.Count(filter);
    for (const store::JobRecord& job : jobs.Query(filter))
      if (!job.request_id.empty()) unfinished[job.request_id] = job.id;
  }
  return unfinished;
}

// The peer's copies of `request_ids` ({"request_id", "job", "state"} each), in batches the
// method accepts; an empty array if the peer did not answer.
json PeerCopies(transport::RequestClient& client, const std::string& peer,
                const std::vector<std::string>& request_ids) {
  constexpr std::size_t kBatch = 500;  // well under find_requests' limit of 1000
  json copies = json::array();
  for (std::size_t begin = 0; begin < request_ids.size(); begin += kBatch) {
    const std::size_t end = std::min(request_ids.size(), begin + kBatch);
    const json body = {{"request_ids", std::vector<std::string>(request_ids.begin() + begin,
                                                                request_ids.begin() + end)}};
    const auto reply = client.Call(transport::RandomUuid(), "find_requests", body.dump(),
                                   std::chrono::seconds(5), std::chrono::milliseconds(500), peer);
    if (!reply || reply->status != transport::ReplyStatus::kOk) {
      Log(LogLevel::kWarning, "peer_unanswered",
          "peer " + peer + " did not answer find_requests; its copies, if any, are not known",
          {{"peer", peer}});
      return json::array();
    }
    const json answer = json::parse(reply->body, nullptr, /*allow_exceptions=*/false);
    if (answer.is_object() && answer["jobs"].is_array())
      for (const json& copy : answer["jobs"]) copies.push_back(copy);
  }
  return copies;
}

}  // namespace

int SupersedeCopiesHeldByPeers(store::StoredJobs jobs, const transport::DaemonDirectory& directory,
                               const transport::Participant& participant, const PeerSelf& self,
                               std::chrono::milliseconds discovery) {
  std::map<std::string, std::string> unfinished = UnfinishedRequests(jobs);
  if (unfinished.empty()) return 0;
  transport::RequestClient client(participant, transport::RandomUuid());
  // Settled once no new daemon matched for the whole window (this daemon's own announcement
  // makes the directory non-empty at once).
  directory.WaitForDaemons(discovery, discovery);
  int superseded = 0;
  for (const transport::DaemonAnnouncementMessage& peer : directory.Live()) {
    if (std::tie(peer.started, peer.id) >= std::tie(self.started, self.id)) continue;
    std::vector<std::string> request_ids;
    for (const auto& [request_id, job] : unfinished) request_ids.push_back(request_id);
    if (request_ids.empty()) break;
    for (const json& copy : PeerCopies(client, peer.id, request_ids)) {
      if (!copy.is_object() || !copy["request_id"].is_string() || !copy["job"].is_string() ||
          !copy["state"].is_string())
        continue;
      // A copy that failed or was cancelled there supersedes nothing: this job still runs here.
      const std::optional<store::JobState> state =
          store::JobStateFromString(copy["state"].get<std::string>());
      if (!state || *state == store::JobState::kFailed || *state == store::JobState::kCancelled)
        continue;
      const auto mine = unfinished.find(copy["request_id"].get<std::string>());
      if (mine == unfinished.end()) continue;
      const std::string rule = "superseded by job " + copy["job"].get<std::string>() +
                               " on daemon " + peer.id + " (the same request id, resubmitted there)";
      jobs.Cancel(mine->second, json{{"field", "request_id"}, {"rule", rule}}.dump());
      jobs.SetMessage(mine->second, rule);
      Log(LogLevel::kInfo, "job_superseded", "job " + mine->second + " " + rule,
          {{"peer", peer.id}, {"peer_job", copy["job"]}}, mine->second);
      unfinished.erase(mine);
      ++superseded;
    }
  }
  return superseded;
}

}  // namespace foid::server
