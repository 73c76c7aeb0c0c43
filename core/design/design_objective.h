#pragma once

// The design objectives on their own, so that the job spec's parser (and its fuzzer) can
// name them without linking the design's numerics.

namespace foid {

/// What the design optimizes (docs/design.md §1 "Design").
enum class DesignObjective {
  kMinPower = 0,  ///< Least costly: minimize c_0 subject to the application set.
  kAOptimal = 1,  ///< Minimize tr M(c)⁻¹.
  kDOptimal = 2,  ///< Maximize log det M(c).
  kEOptimal = 3,  ///< Maximize λ_min M(c).
};
const char* ToString(DesignObjective objective);

}  // namespace foid
