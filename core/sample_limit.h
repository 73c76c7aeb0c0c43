#pragma once

#include <cstddef>

namespace foid {

// The longest signal core accepts, in samples: an input to realize or simulate, a record to
// identify, a designed experiment's length. One bound for every stage, so that whatever one
// stage produces the next accepts; at 8 bytes a sample it caps each signal at 80 MB, which a
// worker holds a few times over (docs/limits-and-faults.md).
inline constexpr std::size_t kMaxSignalSamples = 10'000'000;

}  // namespace foid
