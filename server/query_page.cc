#include "server/query_page.h"

#include <cstdint>
#include <string>

#include "server/job_views.h"
#include "server/result_pages.h"

namespace foid::server {
namespace {

using nlohmann::json;

// Room for what a row's result adds besides the result itself: its key, the separators, or
// the "result_omitted" object that replaces it.
constexpr std::size_t kResultOverheadBytes = 64;

}  // namespace

json JobPage(const std::vector<store::JobRecord>& jobs, int total, const store::JobFilter& filter) {
  json rows = json::array();
  for (const store::JobRecord& job : jobs) rows.push_back(JobStatusJson(job));
  return {{"jobs", rows}, {"total", total}, {"limit", filter.limit}, {"offset", filter.offset}};
}

json JobPageWithResults(store::StoredDocuments documents, const std::vector<store::JobRecord>& jobs,
                        int total, const store::JobFilter& filter) {
  json page = JobPage(jobs, total, filter);
  std::size_t used = page.dump().size() + kResultOverheadBytes * jobs.size();
  for (json& row : page["jobs"]) {
    const std::string job_id = row["job"].get<std::string>();
    const auto stored_bytes = static_cast<std::size_t>(documents.ResultBytes(job_id));
    row["result"] = nullptr;
    if (stored_bytes == 0) continue;  // failed or cancelled before any result
    // The stored document holds the row's result and a little more, so a document that does
    // not fit is not even read; one that does is measured as it will be sent.
    if (used + stored_bytes <= kMaxResultReplyBytes) {
      json document = json::parse(documents.ReadResultRange(job_id, 0, stored_bytes));
      json result = document.contains("result") ? std::move(document["result"]) : json(nullptr);
      const std::size_t bytes = result.dump().size();
      if (used + bytes <= kMaxResultReplyBytes) {
        row["result"] = std::move(result);
        used += bytes;
        continue;
      }
    }
    row["result_omitted"] = {{"bytes", stored_bytes}};
  }
  return page;
}

}  // namespace foid::server
