#include "core/job/experiment_input_cache.h"

#include <algorithm>
#include <utility>

#include "core/invalid_argument.h"

namespace foid {

ExperimentInputCache::ExperimentInputCache(std::size_t capacity) : capacity_(capacity) {
  Require(capacity >= 1, "capacity", "an input cache must hold at least one input");
}

const ExperimentInput& ExperimentInputCache::FindOrDesign(
    std::string_view spec_key, int bound_index, const std::function<ExperimentInput()>& design) {
  const auto held = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& entry) {
    return entry.bound_index == bound_index && entry.spec_key == spec_key;
  });
  if (held != entries_.end()) {
    ++hits_;
    entries_.splice(entries_.begin(), entries_, held);
    return entries_.front().input;
  }
  ++misses_;
  // Designed before anything is evicted: if the design throws, the cache is as it was.
  ExperimentInput input = design();
  if (entries_.size() >= capacity_) entries_.pop_back();
  entries_.push_front(Entry{std::string(spec_key), bound_index, std::move(input)});
  return entries_.front().input;
}

}  // namespace foid
