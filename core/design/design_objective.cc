#include "core/design/design_objective.h"

namespace foid {

const char* ToString(DesignObjective objective) {
  switch (objective) {
    case DesignObjective::kMinPower: return "min-power";
    case DesignObjective::kAOptimal: return "A";
    case DesignObjective::kDOptimal: return "D";
    case DesignObjective::kEOptimal: return "E";
  }
  return "unknown";
}

}  // namespace foid
