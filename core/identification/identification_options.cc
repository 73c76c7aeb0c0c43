#include "core/identification/identification_options.h"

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
  std::abort();  // not a declared enumerator: memory corruption or a bad cast
}

}  // namespace foid
