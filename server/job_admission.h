#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "server/store/job_records.h"

namespace foid::server {

/// How foidd cuts jobs into units and which limits it applies when a spec sets none.
struct AdmissionPolicy {
  int runs_per_unit = 25;           ///< Monte-Carlo runs per unit of an experiment.
  /// For specs without limits.time_s (0 = none): an hour, so a forgotten job cannot hold a
  /// worker forever; docs/limits-and-faults.md "Limits".
  double default_time_limit_s = 3600;
  /// Exact-recursion experiments get larger units (RunsPerUnitByCost); off for a daemon told
  /// --runs-per-unit, whose units then hold exactly that many runs.
  bool exact_units_by_samples = true;
};

/// Validates a submitted job spec with core's parser (the one schema the CLI uses too) and
/// prepares its store row: the spec's text, the fields list/query filter on, and its units.
/// Throws InvalidArgument naming the field and the rule for an invalid spec.
store::NewJob AdmitJob(const nlohmann::json& spec_document, const std::string& request_id,
                       const std::string& client_id, const AdmissionPolicy& policy);

}  // namespace foid::server
