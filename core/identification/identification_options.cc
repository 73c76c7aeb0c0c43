#include "core/identification/identification_options.h"
#include "core/invariant.h"

#include <cstdlib>

namespace foid {

const char* ToString(IdentificationStatus status) {
  switch (status) {
    case IdentificationStatus::kConverged:
      return "converged";
    case IdentificationStatus::kMaxIterations:
      return "max-iterations";
    case IdentificationStatus::kStalled:
      return "stalled";
  }
  FOID_UNREACHABLE("an IdentificationStatus outside the enum");
}

}  // namespace foid
