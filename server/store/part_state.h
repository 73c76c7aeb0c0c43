#pragma once

#include <optional>
#include <string>

namespace foid::store {

/// Where a part of a spread job stands (schema.cc, job_parts). The numbers are stored in
/// job_parts.state and checked there (CHECK state IN (0, 2, 3, 4)): never renumber or reuse
/// one, only append. They follow JobState's where the meaning is the same (0 placed like
/// queued-elsewhere, 2 done, 4 cancelled); 1 was never a part state.
enum class PartState : int {
  kPlaced = 0,     ///< a peer runs its units; they are running here, never claimed
  kDone = 2,       ///< its outputs are stored as its units' results
  kTakenBack = 3,  ///< the peer was lost or refused it: its units run here
  kCancelled = 4,  ///< cancelled with its parent job
};

/// "placed", "done", "taken back", "cancelled".
const char* ToString(PartState state);

/// The inverse of static_cast<int>(state), for values read back from the database; nullopt
/// for any other number.
std::optional<PartState> PartStateFromStoredValue(int value);

/// The state's stored number as SQL text, for a query that a partial index must be able to
/// match (SQLite uses `WHERE state = 0` only when the query says `state = 0` itself, not a
/// bound parameter): the number is written once, in the enum.
std::string PartStateSql(PartState state);

}  // namespace foid::store
