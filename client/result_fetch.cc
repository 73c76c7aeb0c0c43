#include "client/result_fetch.h"

#include <cstdint>

#include "core/job/json_text.h"

namespace foid::client {
namespace {

using nlohmann::json;
using transport::ReplyStatus;

ServiceReply BrokenPages(const std::string& rule) {
  return {ReplyStatus::kInternalError, ErrorDocument("reply.page", rule)};
}

bool IsResult(const ServiceReply& reply) {
  return reply.status == ReplyStatus::kOk || reply.status == ReplyStatus::kJobFailed;
}

}  // namespace

ServiceReply FetchResult(ServiceConnection& connection, const std::string& job_id) {
  ServiceReply reply = connection.Call("result", {{"job", job_id}});
  if (!IsResult(reply) || !reply.body.is_object() || !reply.body.contains("page")) return reply;
  std::string text;
  while (true) {
    const json& page = reply.body["page"];
    if (!page.is_object() || !page.contains("text") || !page["text"].is_string())
      return BrokenPages("a page must carry its text");
    const auto offset = page.value("offset", std::int64_t{-1});
    const auto next = page.value("next_offset", std::int64_t{-1});
    const auto bytes = page.value("bytes", std::int64_t{-1});
    if (offset != static_cast<std::int64_t>(text.size()))
      return BrokenPages("the page at byte " + std::to_string(offset) + " does not follow byte " +
                         std::to_string(text.size()));
    text += page["text"].get_ref<const std::string&>();
    if (next != static_cast<std::int64_t>(text.size()) || next > bytes)
      return BrokenPages("next_offset " + std::to_string(next) + " does not match the text");
    if (next == bytes) break;
    if (next == offset) return BrokenPages("a page made no progress at byte " + std::to_string(next));
    reply = connection.Call("result", {{"job", job_id}, {"offset", next}});
    if (!IsResult(reply)) return reply;
  }
  json document = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded()) return BrokenPages("the assembled result is not JSON");
  reply.body = std::move(document);
  return reply;
}

}  // namespace foid::client
