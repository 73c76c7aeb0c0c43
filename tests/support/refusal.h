#pragma once

// The field and the rule of a caller error (core/invalid_argument.h), for the tests of
// refusals: a test that checks only the exception's type passes whatever field a refusal
// names, or a refusal of another check than the one it meant to reach.

#include <ostream>
#include <string>

#include "core/invalid_argument.h"

namespace foid::test_support {

struct Refusal {
  std::string field, rule;
  bool operator==(const Refusal&) const = default;
};

inline std::ostream& operator<<(std::ostream& out, const Refusal& refusal) {
  return out << "{field \"" << refusal.field << "\", rule \"" << refusal.rule << "\"}";
}

/// The field and the rule of the InvalidArgument `call` throws; {"(nothing thrown)", ""} when
/// it returns. Any other exception propagates, and fails the test as such.
template <class Call>
Refusal RefusalOf(Call&& call) {
  try {
    call();
  } catch (const InvalidArgument& error) {
    return {error.field(), error.rule()};
  }
  return {"(nothing thrown)", ""};
}

}  // namespace foid::test_support
