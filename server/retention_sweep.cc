#include "server/retention_sweep.h"

#include <exception>
#include <sstream>

#include "server/log/logger.h"
#include "server/store/unix_time.h"

namespace foid::server {

std::size_t RetentionSweep::Run(store::StoredJobs jobs, Clock::time_point now) {
  if (retain_days_ <= 0 || now < next_) return 0;
  next_ = now + kInterval;
  try {
    const std::vector<store::PrunedJob> pruned =
        jobs.Prune({.finished_before = store::UnixNow() - retain_days_ * 86400,
                     .limit = kBatchJobs},
                    /*dry_run=*/false);
    if (pruned.empty()) return 0;
    std::ostringstream message;
    message << "pruned " << pruned.size() << (pruned.size() == 1 ? " job" : " jobs")
            << " finished more than " << retain_days_ << " days ago (--retain)";
    Log(LogLevel::kInfo, "jobs_pruned", message.str(),
        {{"jobs", pruned.size()}, {"retain_days", retain_days_}});
    if (static_cast<int>(pruned.size()) == kBatchJobs) next_ = now;  // more are likely due
    return pruned.size();
  } catch (const std::exception& error) {
    // A full disk or a busy file: tried again at the next interval, requests go on.
    Log(LogLevel::kWarning, "prune_failed", std::string("could not prune old jobs (--retain): ") + error.what(),
        {{"error", error.what()}});
    return 0;
  }
}

}  // namespace foid::server
