#include "server/store/part_rows.h"

#include "core/invalid_argument.h"
#include "server/store/job_rows.h"
#include "server/store/store_error.h"

namespace foid::store {

int StoredValue(PartState state) { return static_cast<int>(state); }

PartState StoredPartState(const Statement& row, int column) {
  const int value = row.ColumnInt(column);
  const std::optional<PartState> state = PartStateFromStoredValue(value);
  if (!state) {
    throw StoreError("job_parts.state: stored value " + std::to_string(value) +
                     " is not a PartState");
  }
  return *state;
}

const std::string& NotOnAPeerSql() {
  // The state is written into the text, not bound, for the job_parts_placed partial index.
  static const std::string sql =
      "NOT EXISTS (SELECT 1 FROM job_parts p WHERE p.job_id = job_units.job_id AND p.state = " +
      PartStateSql(PartState::kPlaced) +
      " AND job_units.unit_index >= p.first_unit"
      " AND job_units.unit_index < p.first_unit + p.unit_count)";
  return sql;
}

void InsertParts(SqliteDatabase& database, const std::string& job_id,
                 const std::vector<NewPart>& parts, std::vector<bool>& remote) {
  Statement insert(database, R"sql(
      INSERT INTO job_parts (job_id, part_index, first_unit, unit_count, daemon)
      VALUES (:job_id, :part_index, :first_unit, :unit_count, :daemon))sql");
  for (std::size_t index = 0; index < parts.size(); ++index) {
    const NewPart& part = parts[index];
    const bool fits = part.first_unit >= 0 && part.unit_count >= 1 &&
                      std::size_t(part.first_unit) + std::size_t(part.unit_count) <= remote.size();
    Require(fits && !part.daemon.empty(), "NewJob.parts",
            "must be non-empty unit ranges within the job, each with a daemon");
    for (int unit = part.first_unit; unit < part.first_unit + part.unit_count; ++unit) {
      Require(!remote[std::size_t(unit)], "NewJob.parts", "must not overlap");
      remote[std::size_t(unit)] = true;
    }
    insert.Reset();
    insert.Bind(":job_id", job_id)
        .Bind(":part_index", static_cast<std::int64_t>(index))
        .Bind(":first_unit", part.first_unit)
        .Bind(":unit_count", part.unit_count)
        .Bind(":daemon", part.daemon);
    insert.Run();
  }
}

}  // namespace foid::store
