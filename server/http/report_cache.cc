#include "server/http/report_cache.h"

#include <algorithm>

namespace foid::server {

std::string ReportCache::Get(const std::string& job_id, const std::function<std::string()>& draw) {
  std::lock_guard lock(mutex_);
  const auto kept = std::find_if(reports_.begin(), reports_.end(),
                                 [&](const auto& report) { return report.first == job_id; });
  if (kept != reports_.end()) return kept->second;
  std::string html = draw();
  if (html.size() <= kMaxBytes) {
    bytes_ += html.size();
    reports_.emplace_back(job_id, html);
    while (reports_.size() > kMaxReports || bytes_ > kMaxBytes) {
      bytes_ -= reports_.front().second.size();
      reports_.pop_front();
    }
  }
  return html;
}

}  // namespace foid::server
