#pragma once

#include <cstddef>
#include <functional>
#include <list>
#include <string>
#include <string_view>

#include "core/job/design_jobs.h"

namespace foid {

/// The designed inputs (SDP solution and Monte-Carlo setup) of the experiment power bounds a
/// worker ran units of, so that the next unit of the same bound reuses them instead of
/// solving the same SDP again. An experiment of R runs is R / runs_per_unit units per bound;
/// were each to design its input anew, at R = 1000 that would be 73 % of a worker's
/// instructions (callgrind, CSDP, m = 20). The design is deterministic, so a reused
/// input gives the very output a fresh one would.
///
/// Entries are keyed by the spec's JSON text and the bound's index; the least recently used
/// goes first when `capacity` are held (a worker interleaves the units of a few jobs at most).
class ExperimentInputCache {
 public:
  explicit ExperimentInputCache(std::size_t capacity = 8);

  /// The input of power bound `bound_index` of the spec whose JSON text is `spec_key`: the
  /// one held, or `design()`'s, which is then kept. The reference is valid until the next call.
  const ExperimentInput& FindOrDesign(std::string_view spec_key, int bound_index,
                                      const std::function<ExperimentInput()>& design);

  std::size_t hits() const { return hits_; }
  std::size_t misses() const { return misses_; }
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::string spec_key;
    int bound_index;
    ExperimentInput input;
  };

  std::size_t capacity_;
  std::list<Entry> entries_;  // most recently used first; a few entries, so a linear search
  std::size_t hits_ = 0;
  std::size_t misses_ = 0;
};

}  // namespace foid
