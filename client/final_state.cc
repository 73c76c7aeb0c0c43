#include "client/final_state.h"

#include "core/job/enum_names.h"
#include "core/job/result_enums.h"

namespace foid::client {

bool IsFinalState(std::string_view state) { return EnumFromName<JobStatus>(state).has_value(); }

}  // namespace foid::client
