#include "server/store/job_filter.h"

#include <cmath>

#include "core/invalid_argument.h"
#include "server/store/job_records.h"

namespace foid::store {
namespace {

void RequireNotNan(const std::optional<double>& value, const char* field) {
  Require(!value.has_value() || !std::isnan(*value), std::string("JobFilter.") + field,
          "must be a number (got NaN)");
}

// " WHERE a AND b ..." for the set fields, "" when none is set. Each condition names its own
// parameter; the values are bound by BindJobFilter, never spliced in.
std::string WhereClause(const JobFilter& filter) {
  RequireNotNan(filter.alpha_min, "alpha_min");
  RequireNotNan(filter.alpha_max, "alpha_max");
  RequireNotNan(filter.power_bound_min, "power_bound_min");
  RequireNotNan(filter.power_bound_max, "power_bound_max");
  RequireNotNan(filter.created_after, "created_after");
  RequireNotNan(filter.created_before, "created_before");
  std::string where;
  const auto add = [&where](bool set, const std::string& condition) {
    if (!set) return;
    where += where.empty() ? " WHERE " : " AND ";
    where += condition;
  };
  add(filter.kind.has_value(), "kind = :kind");
  // The state as a literal, not bound: the partial index jobs_not_done (schema.cc) serves a
  // state other than done only when the query spells it out.
  if (filter.state) add(true, "state = " + JobStateSql(*filter.state));
  add(filter.alpha_min.has_value(), "alpha >= :alpha_min");
  add(filter.alpha_max.has_value(), "alpha <= :alpha_max");
  add(filter.objective.has_value(), "objective = :objective");
  // [job min, job max] overlaps [filter min, filter max].
  add(filter.power_bound_min.has_value(), "power_bound_max >= :power_bound_min");
  add(filter.power_bound_max.has_value(), "power_bound_min <= :power_bound_max");
  add(filter.created_after.has_value(), "created_at > :created_after");
  add(filter.created_before.has_value(), "created_at < :created_before");
  // substr, not LIKE: LIKE ignores case, and request ids are compared exactly everywhere else.
  static_assert(kPartRequestIdPrefix == "part:", "the condition below spells the prefix out");
  add(!filter.include_parts, "substr(request_id, 1, 5) <> 'part:'");
  return where;
}

}  // namespace

std::string JobListSql(const JobFilter& filter, std::string_view columns) {
  Require(filter.limit >= 0, "JobFilter.limit",
          "must be >= 0 (got " + std::to_string(filter.limit) + ")");
  Require(filter.offset >= 0, "JobFilter.offset",
          "must be >= 0 (got " + std::to_string(filter.offset) + ")");
  return "SELECT " + std::string(columns) + " FROM jobs" + WhereClause(filter) +
         " ORDER BY created_at DESC, seq DESC LIMIT :limit OFFSET :offset";
}

std::string JobCountSql(const JobFilter& filter) {
  return "SELECT count(*) FROM jobs" + WhereClause(filter);
}

void BindJobFilter(Statement& statement, const JobFilter& filter, bool with_paging) {
  if (filter.kind) statement.Bind(":kind", ToString(*filter.kind));
  if (filter.alpha_min) statement.Bind(":alpha_min", *filter.alpha_min);
  if (filter.alpha_max) statement.Bind(":alpha_max", *filter.alpha_max);
  if (filter.objective) statement.Bind(":objective", *filter.objective);
  if (filter.power_bound_min) statement.Bind(":power_bound_min", *filter.power_bound_min);
  if (filter.power_bound_max) statement.Bind(":power_bound_max", *filter.power_bound_max);
  if (filter.created_after) statement.Bind(":created_after", *filter.created_after);
  if (filter.created_before) statement.Bind(":created_before", *filter.created_before);
  if (with_paging) {
    statement.Bind(":limit", filter.limit);
    statement.Bind(":offset", filter.offset);
  }
}

}  // namespace foid::store
