#include "client/result_fetch.h"

#include <cstdint>
#include <optional>

#include "core/job/json_text.h"
#include "proto/result_paging.h"

namespace foid::client {
namespace {

using nlohmann::json;
using transport::FetchedResult;
using transport::ReplyStatus;

bool IsResult(const ServiceReply& reply) {
  return reply.status == ReplyStatus::kOk || reply.status == ReplyStatus::kJobFailed;
}

}  // namespace

ServiceReply FetchResult(ServiceConnection& connection, const std::string& job_id) {
  ServiceReply reply;  // the latest reply: returned as it came when it is not a result
  FetchedResult fetched =
      transport::FetchResultPages([&](std::int64_t offset) -> std::optional<json> {
        json request = {{"job", job_id}};
        if (offset > 0) request["offset"] = offset;
        reply = connection.Call("result", request);
        if (!IsResult(reply)) return std::nullopt;
        return std::move(reply.body);
      });
  switch (fetched.outcome) {
    case FetchedResult::Outcome::kNoReply:
      return reply;
    case FetchedResult::Outcome::kBroken:
      return {ReplyStatus::kInternalError, ErrorDocument("reply.page", fetched.rule)};
    case FetchedResult::Outcome::kComplete:
      break;
  }
  reply.body = std::move(fetched.document);
  return reply;
}

}  // namespace foid::client
