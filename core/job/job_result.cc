#include "core/job/job_result.h"

#include "core/invariant.h"
#include "core/job/json_archive.h"

namespace foid {
namespace {

JobKind KindOf(const KindResult& result) {
  return std::visit(
      [](const auto& alternative) {
        using T = std::decay_t<decltype(alternative)>;
        if constexpr (std::is_same_v<T, SimulateResult>) return JobKind::kSimulate;
        if constexpr (std::is_same_v<T, IdentifyResult>) return JobKind::kIdentify;
        if constexpr (std::is_same_v<T, DesignJobResult>) return JobKind::kDesign;
        if constexpr (std::is_same_v<T, ExperimentResult>) return JobKind::kExperiment;
        if constexpr (std::is_same_v<T, AdviseResult>) return JobKind::kAdvise;
        if constexpr (std::is_same_v<T, CampaignResult>) return JobKind::kCampaign;
      },
      result);
}

}  // namespace

const char* ToString(JobStatus status) {
  switch (status) {
    case JobStatus::kDone: return "done";
    case JobStatus::kFailed: return "failed";
    case JobStatus::kCancelled: return "cancelled";
  }
  FOID_UNREACHABLE("a JobStatus outside the enum");
}

const result::Model& ModelOf(const KindResult& result) {
  return std::visit([](const auto& kind) -> const result::Model& { return kind.model; }, result);
}

const result::Setup& SetupOf(const KindResult& result) {
  return std::visit([](const auto& kind) -> const result::Setup& { return kind.setup; }, result);
}

KindResult EmptyKindResult(JobKind kind) {
  switch (kind) {
    case JobKind::kSimulate: return SimulateResult{};
    case JobKind::kIdentify: return IdentifyResult{};
    case JobKind::kDesign: return DesignJobResult{};
    case JobKind::kExperiment: return ExperimentResult{};
    case JobKind::kAdvise: return AdviseResult{};
    case JobKind::kCampaign: return CampaignResult{};
  }
  FOID_UNREACHABLE("a JobKind outside the enum");
}

JobResult FinishedJob(JobKind kind, std::optional<JobError> error, KindResult result) {
  FOID_INVARIANT(KindOf(result) == kind);
  JobResult out;
  out.kind = kind;
  out.status = error ? JobStatus::kFailed : JobStatus::kDone;
  out.error = std::move(error);
  out.result = std::move(result);
  return out;
}

nlohmann::json ToJson(const JobResult& job) {
  nlohmann::json out = {{"job", WriteJsonValue(job.job)},
                        {"kind", ToString(job.kind)},
                        {"status", ToString(job.status)},
                        {"error", WriteJsonValue(job.error)},
                        {"timing", WriteJsonValue(job.timing)},
                        {"result", nullptr}};
  if (job.result) {
    FOID_INVARIANT(KindOf(*job.result) == job.kind);
    out["result"] = std::visit([](const auto& result) { return WriteJsonValue(result); }, *job.result);
  }
  if (job.daemon) out["daemon"] = *job.daemon;
  return out;
}

JobResult JobResultFromJson(const nlohmann::json& document) {
  JsonReadArchive archive(document, "");
  JobResult job;
  archive.Field("job", job.job);
  archive.Field("kind", job.kind);
  archive.Field("status", job.status);
  archive.Field("error", job.error);
  archive.Field("timing", job.timing);
  std::optional<nlohmann::json> result;
  archive.Field("result", result);
  archive.OmittableField("daemon", job.daemon);
  archive.Finish();
  if (result && !result->is_null()) {
    KindResult typed = EmptyKindResult(job.kind);
    std::visit([&](auto& alternative) { ReadJsonValue(*result, "result", alternative); }, typed);
    job.result = std::move(typed);
  }
  return job;
}

}  // namespace foid
