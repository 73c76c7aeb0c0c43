#include "client/daemon_merge.h"

#include <algorithm>
#include <vector>

namespace foid::client {
namespace {

using nlohmann::json;
using transport::ReplyStatus;

// The first reply (by daemon id) that is not kOk, if any.
const std::pair<const std::string, DaemonReply>* FirstFailure(
    const std::map<std::string, DaemonReply>& replies) {
  for (const auto& entry : replies)
    if (entry.second.status != ReplyStatus::kOk) return &entry;
  return nullptr;
}

// Newest first, like JobFilter's ORDER BY created_at DESC; created_at is fixed-width ISO 8601
// UTC (server/time_format.h), so text order is time order. Equal times: job id descending, a
// stable order (one daemon breaks ties by its submission sequence, which daemons do not share).
bool Newer(const json& a, const json& b) {
  const std::string a_time = a.value("created_at", ""), b_time = b.value("created_at", "");
  if (a_time != b_time) return a_time > b_time;
  return a.value("job", "") > b.value("job", "");
}

}  // namespace

std::string OwnerReply(const std::map<std::string, DaemonReply>& replies) {
  for (const auto& [daemon, reply] : replies)
    if (reply.status != ReplyStatus::kNotFound) return daemon;
  return replies.begin()->first;
}

DaemonReply MergePages(const std::map<std::string, DaemonReply>& replies, int offset, int limit) {
  if (const auto* failure = FirstFailure(replies)) return failure->second;
  std::vector<json> rows;
  long long total = 0;
  for (const auto& [daemon, reply] : replies) {
    total += reply.body.value("total", 0);
    for (json row : reply.body["jobs"]) {
      row["daemon"] = daemon;
      rows.push_back(std::move(row));
    }
  }
  std::stable_sort(rows.begin(), rows.end(), Newer);
  json page = json::array();
  for (std::size_t i = static_cast<std::size_t>(offset);
       i < rows.size() && i < static_cast<std::size_t>(offset) + static_cast<std::size_t>(limit); ++i)
    page.push_back(std::move(rows[i]));
  return {ReplyStatus::kOk, {{"jobs", page}, {"total", total}, {"limit", limit}, {"offset", offset}}};
}

DaemonReply MergeHealth(const std::map<std::string, DaemonReply>& replies) {
  json daemons = json::array();
  json jobs = {{"queued", 0}, {"running", 0}, {"done", 0}, {"failed", 0}, {"cancelled", 0}};
  json workers = {{"total", 0}, {"busy", 0}};
  for (const auto& [daemon, reply] : replies) {
    if (reply.status != ReplyStatus::kOk) continue;
    daemons.push_back(reply.body);
    for (auto& [state, count] : jobs.items())
      count = count.get<long long>() + reply.body["jobs"].value(state, 0LL);
    for (auto& [name, count] : workers.items())
      count = count.get<long long>() + reply.body["workers"].value(name, 0LL);
  }
  if (daemons.empty()) return replies.begin()->second;
  json merged = daemons[0];
  merged["daemons"] = daemons;
  merged["service"] = {{"daemons", daemons.size()}, {"jobs", jobs}, {"workers", workers}};
  return {ReplyStatus::kOk, merged};
}

}  // namespace foid::client
