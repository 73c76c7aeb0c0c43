#pragma once

// The job result as types (docs/results.md): one envelope over one struct per kind. Every
// producer builds these and every reader reads them; the JSON on the wire and in the store
// is ToJson of them, and JobResultFromJson reads it back strictly.

#include <optional>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "core/job/campaign_result.h"
#include "core/job/job_error.h"
#include "core/job/kind_results.h"
#include "core/job/result_enums.h"

namespace foid {

/// Through foidd also how long the job queued and in how many units it ran.
struct JobTiming {
  double seconds = 0.0;
  std::optional<double> queued_seconds;
  std::optional<int> units;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("seconds", seconds);
    a.OmittableField("queued_seconds", queued_seconds);
    a.OmittableField("units", units);
  }
};

/// The kind's result; the alternative follows JobResult::kind.
using KindResult =
    std::variant<SimulateResult, IdentifyResult, DesignJobResult, ExperimentResult, AdviseResult,
                 CampaignResult>;

struct JobResult {
  std::optional<std::string> job;  ///< null in-process
  JobKind kind = JobKind::kSimulate;
  JobStatus status = JobStatus::kFailed;
  std::optional<JobError> error;
  std::optional<JobTiming> timing;  ///< null for a job that failed or was cancelled before it ran
  std::optional<KindResult> result;  ///< null for a job that ended before it produced one
  /// The daemon that holds the job, as `foid result` adds it (absent in-process and in the store).
  std::optional<std::string> daemon;

  bool Done() const { return status == JobStatus::kDone; }
};

/// The JSON object of docs/results.md. Aborts if `result` holds another kind's alternative.
nlohmann::json ToJson(const JobResult& job);

/// Reads a job result strictly; throws InvalidArgument naming the first field that breaks
/// the contract (path from the document root, e.g. "result.spectrum.c[3]").
JobResult JobResultFromJson(const nlohmann::json& document);

/// The model and the setup every kind's result carries.
const result::Model& ModelOf(const KindResult& result);
const result::Setup& SetupOf(const KindResult& result);

/// A job that ran in this process: done unless `error`, with `result` (of `kind`).
JobResult FinishedJob(JobKind kind, std::optional<JobError> error, KindResult result);

/// The alternative of KindResult that holds `kind`'s result.
KindResult EmptyKindResult(JobKind kind);

}  // namespace foid
