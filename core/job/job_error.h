#pragma once

#include <string>

namespace foid {

/// Why a job failed, or a unit of it: the field of the spec (or "worker", "daemon",
/// "simulation", …) and the rule it broke, as InvalidArgument carries them.
struct JobError {
  std::string field;
  std::string rule;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("field", field);
    a.Field("rule", rule);
  }
};

}  // namespace foid
