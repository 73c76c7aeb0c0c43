#pragma once

// What a job computes, on its own so that the store and the client can name a kind without
// the spec parser (core/job/job_spec.h) and the numerics it pulls in.

#include <array>
#include <optional>
#include <string_view>

#include "core/job/enum_values.h"

namespace foid {

/// What a job computes. Persisted (jobs.kind) and sent over the wire by name, never by number.
enum class JobKind { kSimulate, kIdentify, kDesign, kExperiment, kAdvise, kCampaign };

/// "simulate", "identify", "design", "experiment", "advise", "campaign".
const char* ToString(JobKind kind);

template <> struct EnumValues<JobKind> {
  static constexpr std::array values{JobKind::kSimulate, JobKind::kIdentify, JobKind::kDesign,
                                     JobKind::kExperiment, JobKind::kAdvise, JobKind::kCampaign};
};

/// The kind named `name` (one of ToString's names, case and all), or nullopt.
std::optional<JobKind> JobKindFromName(std::string_view name);

}  // namespace foid
