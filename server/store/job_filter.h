#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/job/job_kind.h"
#include "server/store/job_state.h"
#include "server/store/sqlite_statement.h"

namespace foid::store {

/// Which jobs StoredJobs::Query and Count return. Every field is optional; the set ones are
/// AND-combined. Results are newest first: created_at descending, later submission first on
/// equal times. (The empty braces let GCC 12 accept designated initializers such as
/// JobFilter{.kind = JobKind::kDesign, .limit = 50} under -Wextra.)
struct JobFilter {
  std::optional<JobKind> kind{};
  std::optional<JobState> state{};
  std::optional<double> alpha_min{}, alpha_max{};  // inclusive; jobs without alpha never match
  std::optional<std::string> objective{};
  // Jobs whose [power_bound_min, power_bound_max] overlaps this interval (ends inclusive; a
  // missing end is unbounded). Jobs without a power bound never match.
  std::optional<double> power_bound_min{}, power_bound_max{};
  std::optional<double> created_after{}, created_before{};  // unix seconds, both exclusive
  // false: leave out the parts of spread experiments (request id kPartRequestIdPrefix…), as
  // `foid list` does unless --parts.
  bool include_parts = true;
  int limit = 20;                                           // ≥ 0; paging
  int offset = 0;                                           // ≥ 0
  // Query fills spec_json and result_json only when set: documents can be megabytes (an
  // identify job's data, a simulation's signals), and a list needs none of them.
  bool include_documents = false;
};

// The SQL behind Query and Count, exposed so that tests can EXPLAIN QUERY PLAN what runs.
// Throws InvalidArgument (core/invalid_argument.h) naming the JobFilter field for a negative
// limit or offset or a NaN bound.

/// SELECT `columns` FROM jobs WHERE <filter>
///   ORDER BY created_at DESC, seq DESC LIMIT :limit OFFSET :offset.
std::string JobListSql(const JobFilter& filter, std::string_view columns);

/// SELECT count(*) FROM jobs WHERE <filter>.
std::string JobCountSql(const JobFilter& filter);

/// Binds the filter's values to a statement prepared from JobListSql or JobCountSql (the same
/// filter; limit and offset only for the list).
void BindJobFilter(Statement& statement, const JobFilter& filter, bool with_paging);

}  // namespace foid::store
