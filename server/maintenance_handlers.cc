// The request handlers that look after the database rather than jobs: prune and backup
// (docs/service.md "Retention and backup"). Both are control methods: under DDS Security only
// a submitter's permissions reach them (proto/wire_messages.h, IsControlMethod).
#include <chrono>
#include <filesystem>

#include "core/job/json_text.h"
#include "server/request_decoder.h"
#include "server/request_handlers.h"
#include "server/store/unix_time.h"
#include "server/time_format.h"

namespace foid::server {

using nlohmann::json;

namespace {
constexpr double kSecondsPerDay = 86400;
}  // namespace

RequestHandlers::Outcome RequestHandlers::Prune(const transport::RequestMessage&,
                                                const json& body) {
  PruneRequest request = ReadPruneBody(body);
  request.filter.finished_before = store::UnixNow() - request.older_than_days * kSecondsPerDay;
  const std::vector<store::PrunedJob> pruned = store_.jobs().Prune(request.filter, request.dry_run);
  json jobs = json::array();
  for (const store::PrunedJob& job : pruned) {
    jobs.push_back({{"job", job.id},
                    {"kind", ToString(job.kind)},
                    {"state", store::ToString(job.state)},
                    {"finished_at", FormatUtc(job.finished_at)}});
  }
  return {transport::ReplyStatus::kOk,
          {{"dry_run", request.dry_run},
           {"older_than_days", request.older_than_days},
           {"jobs", jobs},
           // A full batch: more may match (a dry run lists only the first batch).
           {"more", static_cast<int>(pruned.size()) == request.filter.limit}}};
}

RequestHandlers::Outcome RequestHandlers::Backup(const transport::RequestMessage&,
                                                 const json& body) {
  const std::string file = ReadBackupBody(body);
  const auto start = std::chrono::steady_clock::now();
  store_.Backup(file);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code error;
  const auto bytes = std::filesystem::file_size(file, error);
  return {transport::ReplyStatus::kOk,
          {{"file", file}, {"bytes", error ? 0 : bytes}, {"seconds", seconds}}};
}

}  // namespace foid::server
