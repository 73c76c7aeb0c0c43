#pragma once

// Invariant checks: conditions that only a bug in foid can break, never a user's input (which
// gets an InvalidArgument naming the field and the rule, core/invalid_argument.h). A failed
// check prints the file, the line and the condition on stderr before it aborts, so that a
// worker's SIGABRT arrives in foidd's log with the place it came from.

namespace foid {

/// Prints "foid: invariant failed at FILE:LINE: WHAT" on stderr and aborts.
[[noreturn]] void InvariantFailed(const char* file, int line, const char* what);

}  // namespace foid

/// Aborts, naming the condition, unless `condition` holds.
#define FOID_INVARIANT(condition) \
  ((condition) ? static_cast<void>(0) : ::foid::InvariantFailed(__FILE__, __LINE__, #condition))

/// A place the code cannot reach (after a switch that handles every enumerator): aborts,
/// saying why it should not have been reached.
#define FOID_UNREACHABLE(why) ::foid::InvariantFailed(__FILE__, __LINE__, why)
