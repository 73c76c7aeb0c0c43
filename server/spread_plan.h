#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "proto/wire_messages.h"
#include "server/store/job_records.h"

namespace foid::server {

/// Which peers take which units of a spread experiment (docs/service.md "Several daemons"). The units
/// are cut into contiguous groups in proportion to each daemon's workers: this daemon keeps
/// the first group (and the rounding), then the peers follow least loaded first ((queued +
/// running jobs) / workers, then id). A peer whose share rounds to no unit gets none; with no
/// peers, or one unit, the job stays whole here (no parts). `peers` excludes this daemon.
std::vector<store::NewPart> PlanParts(std::size_t unit_count, int own_workers,
                                      std::vector<transport::DaemonAnnouncementMessage> peers);

/// The request id a coordinator submits part `index` of its job with: the same after a
/// restart or a lost reply, so a resubmission returns the peer's existing copy.
std::string PartRequestId(const std::string& coordinator, const std::string& job_id, int index);

/// The parent a part's request id names, "COORDINATOR:JOB" (what `list` shows as part_of);
/// empty for a request id that is not a part's.
std::string PartOf(const std::string& request_id);

}  // namespace foid::server
