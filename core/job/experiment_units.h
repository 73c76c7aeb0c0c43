#pragma once

#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/job/job_spec.h"

namespace foid {

/// A piece of a job that one worker runs alone. Simulate, identify and design jobs are one
/// unit; an experiment is split into (power bound, block of Monte-Carlo runs) units (one in
/// mode "min-power", whose power levels run in sequence), so
/// several workers can share it. Every run is deterministic by its index (RunMonteCarloTrial),
/// so the merged result does not depend on how the runs were split or scheduled.
struct JobUnit {
  int bound_index = 0;  ///< Row of monte_carlo.table (experiments only).
  int first_run = 0;
  int run_count = 0;    ///< 0: the whole job in one unit.
};

nlohmann::json ToJson(const JobUnit& unit);
/// Throws InvalidArgument naming the field for a malformed unit.
JobUnit JobUnitFromJson(const nlohmann::json& document);

/// Splits a job into units of at most `runs_per_unit` Monte-Carlo runs (experiments), or one
/// whole-job unit (every other kind). runs_per_unit ≥ 1. A part of a spread experiment
/// (placement.part) is the units it names, as its coordinator planned them.
std::vector<JobUnit> PlanJobUnits(const JobSpec& spec, int runs_per_unit);

/// Runs one unit. For a whole-job unit this is RunJob(spec); for an experiment unit it is the
/// design of its power bound and its runs: {"bound_index", "first_run", "row", "runs": [...]}.
nlohmann::json RunJobUnit(const JobSpec& spec, const JobUnit& unit);

class ExperimentInputCache;
/// RunJobUnit, taking an experiment unit's designed input from `inputs` when an earlier unit of
/// the same spec (`spec_key`: its JSON text) and power bound designed it, and keeping it there
/// otherwise. The output is the same as without the cache.
nlohmann::json RunJobUnit(const JobSpec& spec, const JobUnit& unit, ExperimentInputCache& inputs,
                          std::string_view spec_key);

/// Combines the outputs of every unit of PlanJobUnits (any order) into the job's result,
/// exactly what RunJob(spec) returns. Throws InvalidArgument if a unit is missing. A part's
/// result is not merged: {"kind", "status": "done", "part": {job, coordinator, index},
/// "units": [outputs in the part's order]}, which its coordinator merges with its other units.
nlohmann::json MergeJobUnits(const JobSpec& spec, const std::vector<nlohmann::json>& outputs);

}  // namespace foid
