#pragma once

// The names of the spec's settings that are enums (docs/job-spec.md "Fields"): each value's
// text is its ToString, and EnumValues lists the values a spec may name.

#include <array>

#include "core/design/input_design.h"
#include "core/job/enum_names.h"
#include "core/job/job_spec.h"

namespace foid {

/// "relative-frequency-error", "frequency-error", "hessian" ("design.application.criterion").
const char* ToString(DesignCriterion criterion);

/// "all", "numerator", "denominator" ("model.free" by name); "indices" for a listed set, which
/// the spec gives as an array, never by that name.
const char* ToString(FreeSet free_set);

template <> struct EnumValues<DesignCriterion> {
  static constexpr std::array values{DesignCriterion::kRelativeFrequencyError,
                                     DesignCriterion::kFrequencyError, DesignCriterion::kHessian};
};
template <> struct EnumValues<SdpBackend> {
  static constexpr std::array values{SdpBackend::kCsdp, SdpBackend::kDsdp};
};
/// The sets "model.free" may name (FreeSet::kIndices is a list instead).
template <> struct EnumValues<FreeSet> {
  static constexpr std::array values{FreeSet::kAll, FreeSet::kNumerator, FreeSet::kDenominator};
};

}  // namespace foid
