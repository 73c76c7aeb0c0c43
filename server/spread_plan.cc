#include "server/spread_plan.h"

#include <algorithm>
#include <tuple>

namespace foid::server {

std::vector<store::NewPart> PlanParts(std::size_t unit_count, int own_workers,
                                      std::vector<transport::DaemonAnnouncementMessage> peers) {
  std::erase_if(peers, [](const auto& peer) { return peer.workers < 1; });
  if (peers.empty() || unit_count < 2) return {};
  const auto load = [](const transport::DaemonAnnouncementMessage& peer) {
    return double(peer.queue_length + peer.running) / peer.workers;
  };
  std::sort(peers.begin(), peers.end(), [&](const auto& a, const auto& b) {
    return std::make_tuple(load(a), a.id) < std::make_tuple(load(b), b.id);
  });
  double workers = std::max(1, own_workers);
  for (const auto& peer : peers) workers += peer.workers;
  // Units of each peer, rounded down; this daemon keeps the rest (at least its own share).
  std::vector<store::NewPart> parts;
  std::size_t given = 0;
  for (const auto& peer : peers) {
    const auto share = static_cast<std::size_t>(double(unit_count) * peer.workers / workers);
    if (share == 0) continue;
    parts.push_back({0, static_cast<int>(share), peer.id});
    given += share;
  }
  std::size_t next = unit_count - given;  // the local group is [0, next)
  for (store::NewPart& part : parts) {
    part.first_unit = static_cast<int>(next);
    next += static_cast<std::size_t>(part.unit_count);
  }
  return parts;
}

std::string PartRequestId(const std::string& coordinator, const std::string& job_id, int index) {
  return std::string(store::kPartRequestIdPrefix) + coordinator + ":" + job_id + ":" +
         std::to_string(index);
}

std::string PartOf(const std::string& request_id) {
  const std::string_view prefix = store::kPartRequestIdPrefix;
  const std::size_t index_colon = request_id.rfind(':');
  if (request_id.rfind(prefix, 0) != 0 || index_colon <= prefix.size()) return "";
  return request_id.substr(prefix.size(), index_colon - prefix.size());
}

}  // namespace foid::server
