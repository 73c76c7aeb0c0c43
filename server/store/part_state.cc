#include "server/store/part_state.h"

#include <array>

#include "core/invariant.h"

namespace foid::store {
namespace {

constexpr std::array kAllPartStates = {PartState::kPlaced, PartState::kDone, PartState::kTakenBack,
                                       PartState::kCancelled};

}  // namespace

const char* ToString(PartState state) {
  switch (state) {
    case PartState::kPlaced:
      return "placed";
    case PartState::kDone:
      return "done";
    case PartState::kTakenBack:
      return "taken back";
    case PartState::kCancelled:
      return "cancelled";
  }
  FOID_UNREACHABLE("a PartState outside the enum");
}

std::optional<PartState> PartStateFromStoredValue(int value) {
  for (const PartState state : kAllPartStates) {
    if (value == static_cast<int>(state)) return state;
  }
  return std::nullopt;
}

std::string PartStateSql(PartState state) { return std::to_string(static_cast<int>(state)); }

}  // namespace foid::store
