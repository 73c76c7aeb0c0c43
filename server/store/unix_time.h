#pragma once

#include <chrono>

namespace foid::store {

/// The wall clock as unix seconds (UTC, with fraction): what the store writes into created_at,
/// started_at and finished_at, and the daemon's one "now" (server/time_format.h re-exports it).
inline double UnixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace foid::store
