#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/job/job_kind.h"
#include "server/store/job_state.h"
#include "server/store/part_state.h"

namespace foid::store {

/// How every part of a spread experiment's request id begins (server/spread_plan.h's
/// PartRequestId, "part:COORDINATOR:JOB:INDEX"); admission keeps it for parts alone, so it
/// tells a part from any other job (JobFilter::include_parts, `foid list --parts`).
inline constexpr std::string_view kPartRequestIdPrefix = "part:";

/// Units [first_unit, first_unit + unit_count) of a spread job, handed to the peer `daemon`.
struct NewPart {
  int first_unit = 0;
  int unit_count = 1;
  std::string daemon{};
};

/// What the daemon stores for an accepted submit: the spec's text plus the few fields that
/// list and query filter on, already extracted from it.
struct NewJob {
  // Client-chosen, non-empty; UNIQUE: resubmitting it returns the original job.
  std::string request_id{};
  std::string client_id{};
  JobKind kind = JobKind::kSimulate;  // stored as its name (jobs.kind)
  std::string spec_json{};        // the job spec as submitted (canonical JSON text)
  std::optional<double> alpha{};  // fractional order, when the plant has one
  std::string objective{};        // "", "min-power", "A", "D", "E"
  // The power bound δ (or the sweep's range). A single value may be given in either field; it
  // is stored as the range [δ, δ].
  std::optional<double> power_bound_min{}, power_bound_max{};
  double time_limit_s = 0;           // 0 = none
  std::vector<std::string> units{};  // ≥ 1 unit payloads (JSON text), executed independently
  // Contiguous, disjoint unit ranges run by peers (a spread experiment); the rest run here.
  std::vector<NewPart> parts{};
};

/// A part of a spread job as stored (schema.cc, job_parts): its index, units and peer.
struct PartRecord {
  std::string job_id;
  int index = 0;
  int first_unit = 0, unit_count = 1;
  std::string daemon, peer_job;  // peer_job empty until the peer accepted the part
  PartState state = PartState::kPlaced;
};

/// A job as stored.
struct JobRecord {
  std::string id, request_id, client_id;
  JobKind kind = JobKind::kSimulate;
  JobState state = JobState::kQueued;
  // result/error are empty until set. StoredJobs::Query leaves spec_json and result_json empty
  // unless JobFilter::include_documents is set.
  std::string spec_json, result_json, error_json, message;
  double progress = 0;    // units_done / units_total while running; 1 when done
  double created_at = 0;  // unix seconds (UTC, with fraction)
  std::optional<double> started_at, finished_at;
  int attempts = 0;  // times the job went from queued to running (> 1 after a requeue)
  std::optional<double> alpha;
  std::string objective;
  std::optional<double> power_bound_min, power_bound_max;
  double time_limit_s = 0;
  int units_total = 0, units_done = 0;
};

struct SubmitOutcome {
  JobRecord job;
  bool duplicate = false;  // the request_id was known: `job` is the original, nothing was written
};

/// One independently executed piece of a job.
struct UnitRecord {
  std::string job_id;
  int index = 0;
  std::string payload_json;
  JobState state = JobState::kQueued;
  std::string result_json;  // empty until done
  int attempts = 0;         // times a worker claimed it
};

/// Which finished jobs StoredJobs::Prune removes: every condition given must hold.
struct PruneFilter {
  double finished_before = 0;       ///< unix seconds: finished strictly before this
  std::optional<JobState> state{};  ///< done, failed or cancelled; unset: any of them
  std::optional<JobKind> kind{};    ///< unset: any kind
  int limit = 1000;                 ///< at most this many in one call (one transaction)
};

/// A job StoredJobs::Prune removed (or, in a dry run, would remove).
struct PrunedJob {
  std::string id;
  JobKind kind = JobKind::kSimulate;
  JobState state = JobState::kDone;
  double finished_at = 0;
};

/// Jobs per state, over the whole database.
struct StateCounts {
  int queued = 0, running = 0, done = 0, failed = 0, cancelled = 0;
};

}  // namespace foid::store
