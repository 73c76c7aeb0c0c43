#pragma once

#include <nlohmann/json.hpp>

#include "server/store/job_records.h"

namespace foid::server {

/// What `status`, `list` and `query` show of a job: id, kind, state, progress, message,
/// times (ISO 8601 UTC), attempts, units, the fields that queries filter on, and part_of: for
/// a part of a spread experiment its parent "COORDINATOR:JOB", else null.
nlohmann::json JobStatusJson(const store::JobRecord& job);

/// The result document of a finished job (docs/design.md §4): {job, kind, status, error, timing,
/// result}. For a job that ended without one (cancelled, or failed before any unit ran) it is
/// assembled from the record, with result null.
nlohmann::json JobResultJson(const store::JobRecord& job);

}  // namespace foid::server
