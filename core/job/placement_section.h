#pragma once

// The "placement" section of a job spec: where the daemon may run the job's units. foid run
// ignores it (one process); foidd reads it (docs/service.md "Several daemons").

#include <optional>
#include <string>
#include <vector>

#include "core/job/json_reader.h"

namespace foid {

/// One Monte-Carlo block of an experiment, as a part names it (see JobUnit, which it mirrors).
struct PartUnit {
  int bound_index = 0;
  int first_run = 0;
  int run_count = 0;
};

/// A part of a spread experiment: the units one daemon runs for a coordinator that holds the
/// parent job. The daemon that runs it stores it as a job of its own, whose result is the
/// units' outputs rather than a merged table.
struct JobPart {
  std::string parent_job;     ///< the coordinator's job id
  std::string coordinator;    ///< the coordinator's daemon id
  int index = 0;              ///< part number within the parent, 0, 1, ...
  std::vector<PartUnit> units;  ///< ≥ 1, in PlanJobUnits order, non-overlapping
};

/// `"placement": {"spread": true}` asks foidd to share an experiment's units with live peer
/// daemons; `"part": {...}` is what the coordinator sends a peer (never spread again).
struct PlacementSpec {
  bool spread = false;
  std::optional<JobPart> part;
};

/// The most units one part may name: bounds the work a single request can ask to be checked.
inline constexpr int kMaximumPartUnits = 100000;

/// Reads the section; throws InvalidArgument naming the field and the rule. Whether a part's
/// units fit the experiment is checked by the daemon that admits it (against its plan).
PlacementSpec ReadPlacementSection(JsonObjectReader placement);

}  // namespace foid
