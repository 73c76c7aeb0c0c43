#include "core/job/job_kind.h"

#include "core/invariant.h"
#include "core/job/enum_names.h"

namespace foid {

const char* ToString(JobKind kind) {
  switch (kind) {
    case JobKind::kSimulate: return "simulate";
    case JobKind::kIdentify: return "identify";
    case JobKind::kDesign: return "design";
    case JobKind::kExperiment: return "experiment";
    case JobKind::kAdvise: return "advise";
    case JobKind::kCampaign: return "campaign";
  }
  FOID_UNREACHABLE("a JobKind outside the enum");
}

std::optional<JobKind> JobKindFromName(std::string_view name) { return EnumFromName<JobKind>(name); }

}  // namespace foid
