#pragma once

#include <string>

namespace foid::store {

/// foidd's check of its database at start, before any connection may write to it (a migration
/// or a WAL checkpoint would spread the damage, or bury the evidence):
///  - a file that is not an SQLite database (its first bytes are not "SQLite format 3") throws
///    StoreError (StoreFault::kOther) saying so;
///  - a file that SQLite cannot read, or in which PRAGMA quick_check finds a fault, throws
///    StoreError (StoreFault::kDamaged) with DamagedDatabaseMessage, which says how to restore
///    or salvage it;
///  - an SQLite file of another program throws StoreError as RequireFoidDatabase does.
/// A missing file passes (foidd creates it). Reads through a read-only connection of its own,
/// so the file is left as it was whatever the verdict. quick_check reads every page: its cost
/// grows with the file (docs/limits-and-faults.md "A damaged file" has the figures).
void CheckDatabaseAtStart(const std::string& path);

}  // namespace foid::store
