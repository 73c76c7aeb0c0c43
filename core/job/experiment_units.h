#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/job/job_result.h"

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

/// Exact-recursion experiments are split into units of at least this many simulated samples
/// (RunsPerUnitByCost). A unit costs foidd about a millisecond of serial work (its claim and its
/// completion, each a committed transaction, and its output parsed and stored), while 25 exact
/// runs of 500 samples are ≈ 1.3 ms of a worker's: at R = 10^4 that made the job 1.4-1.6× as
/// slow through foidd as `foid run`. 250 000 samples are ≈ 25 ms of exact-recursion work
/// (≈ 100 ns a sample and run, bench/results.md "One run against N"); CVODE runs cost ≈ 150× more a sample.
inline constexpr std::int64_t kExactUnitSamples = 250'000;

/// The runs per unit for `spec` from a daemon's `runs_per_unit`: that, or for an experiment
/// simulated by the exact recursion as many runs as make kExactUnitSamples samples, if more
/// (at most experiment.runs).
int RunsPerUnitByCost(const JobSpec& spec, int runs_per_unit);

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
/// exactly what RunJob(spec) returns; a whole-job unit's output is read strictly (a worker's
/// bytes are checked against the contract). Throws InvalidArgument if a unit is missing.
JobResult MergeJobUnits(const JobSpec& spec, const std::vector<nlohmann::json>& outputs);

/// A part of a spread experiment (placement.part) is not merged: {"kind", "status": "done",
/// "part": {job, coordinator, index}, "units": [outputs in the part's order]}, which its
/// coordinator merges with its other units.
nlohmann::json MergePartUnits(const JobSpec& spec, const std::vector<nlohmann::json>& outputs);

}  // namespace foid
