#include "server/retention_sweep.h"

#include <exception>
#include <ostream>

#include "server/store/unix_time.h"

namespace foid::server {

void RetentionSweep::Run(store::JobStore& store, Clock::time_point now, std::ostream& log) {
  if (retain_days_ <= 0 || now < next_) return;
  next_ = now + kInterval;
  try {
    const std::vector<store::PrunedJob> pruned =
        store.Prune({.finished_before = store::UnixNow() - retain_days_ * 86400,
                     .limit = kBatchJobs},
                    /*dry_run=*/false);
    if (pruned.empty()) return;
    log << "foidd: pruned " << pruned.size() << (pruned.size() == 1 ? " job" : " jobs")
        << " finished more than " << retain_days_
        << " days ago (--retain)\n";
    if (static_cast<int>(pruned.size()) == kBatchJobs) next_ = now;  // more are likely due
  } catch (const std::exception& error) {
    // A full disk or a busy file: tried again at the next interval, requests go on.
    log << "foidd: could not prune old jobs (--retain): " << error.what() << "\n";
  }
}

}  // namespace foid::server
