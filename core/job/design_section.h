#pragma once

// Readers of job-spec sections, for ParseJobSpec (core/job/job_spec.cc): each reads its fields
// into `spec`, throws InvalidArgument naming the field and the rule, and rejects unknown keys.

#include <cstdint>
#include <string>

#include "core/job/job_spec.h"
#include "core/job/json_reader.h"

namespace foid {

/// `key` as a seed (a whole number ≥ 0), or `fallback` if absent.
std::uint64_t ReadSeed(JsonObjectReader& reader, const std::string& key, std::uint64_t fallback);

/// The "design" section: objective, FIR length, bounds, signal seed, solver, application.
void ReadDesignSection(JsonObjectReader design, JobSpec& spec);

/// The "experiment" section: runs, seed, power bounds, and the mode (ReadMinPowerFields).
void ReadExperimentSection(JsonObjectReader experiment, JobSpec& spec);

}  // namespace foid
