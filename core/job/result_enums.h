#pragma once

// The enums of the result contract, each with every value the JSON may name, for
// JsonReadArchive (a value's text is its ToString).

#include <array>

#include "core/design/design_objective.h"
#include "core/identification/fractional_order_fit.h"
#include "core/identification/identification_options.h"
#include "core/job/job_kind.h"
#include "core/job/json_archive.h"
#include "core/sdp/semidefinite_program.h"
#include "core/simulation/signal_family_name.h"

namespace foid {

/// How a job ended: the result's `status`.
enum class JobStatus { kDone, kFailed, kCancelled };
/// "done", "failed", "cancelled".
const char* ToString(JobStatus status);

template <> struct EnumValues<JobStatus> {
  static constexpr std::array values{JobStatus::kDone, JobStatus::kFailed, JobStatus::kCancelled};
};
template <> struct EnumValues<SdpStatus> {
  static constexpr std::array values{SdpStatus::kOptimal,        SdpStatus::kInaccurate,
                                     SdpStatus::kPrimalInfeasible, SdpStatus::kDualInfeasible,
                                     SdpStatus::kMaxIterations,  SdpStatus::kNumericalError};
};
template <> struct EnumValues<DesignObjective> {
  static constexpr std::array values{DesignObjective::kMinPower, DesignObjective::kAOptimal,
                                     DesignObjective::kDOptimal, DesignObjective::kEOptimal};
};
template <> struct EnumValues<IdentificationStatus> {
  static constexpr std::array values{IdentificationStatus::kConverged,
                                     IdentificationStatus::kMaxIterations,
                                     IdentificationStatus::kStalled};
};
template <> struct EnumValues<FractionalParameter> {
  static constexpr std::array values{FractionalParameter::kGain, FractionalParameter::kTimeConstant,
                                     FractionalParameter::kAlpha};
};
template <> struct EnumValues<SignalFamily> {
  static constexpr std::array values{SignalFamily::kGaussian, SignalFamily::kMultisine,
                                     SignalFamily::kBinary};
};

}  // namespace foid
