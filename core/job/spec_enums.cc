#include "core/job/spec_enums.h"

#include "core/invariant.h"

namespace foid {

const char* ToString(DesignCriterion criterion) {
  switch (criterion) {
    case DesignCriterion::kRelativeFrequencyError: return "relative-frequency-error";
    case DesignCriterion::kFrequencyError: return "frequency-error";
    case DesignCriterion::kHessian: return "hessian";
  }
  FOID_UNREACHABLE("a DesignCriterion outside the enum");
}

const char* ToString(FreeSet free_set) {
  switch (free_set) {
    case FreeSet::kAll: return "all";
    case FreeSet::kNumerator: return "numerator";
    case FreeSet::kDenominator: return "denominator";
    case FreeSet::kIndices: return "indices";
  }
  FOID_UNREACHABLE("a FreeSet outside the enum");
}

}  // namespace foid
