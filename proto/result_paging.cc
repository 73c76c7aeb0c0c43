#include "proto/result_paging.h"

#include <utility>

namespace foid::transport {
namespace {

using nlohmann::json;

FetchedResult Broken(std::string rule) {
  return {FetchedResult::Outcome::kBroken, json(), std::move(rule)};
}

std::int64_t IntegerOr(const json& page, const char* key, std::int64_t fallback) {
  const auto found = page.find(key);
  return found != page.end() && found->is_number_integer() ? found->get<std::int64_t>() : fallback;
}

// Whether a `result` reply body is a page (rather than the whole document).
bool IsResultPage(const json& body) { return body.is_object() && body.contains("page"); }

}  // namespace

FetchedResult FetchResultPages(const ResultPageCall& call, std::int64_t max_bytes) {
  std::optional<json> body = call(0);
  if (!body) return {FetchedResult::Outcome::kNoReply, json(), ""};
  if (!IsResultPage(*body)) return {FetchedResult::Outcome::kComplete, std::move(*body), ""};
  std::string text;
  while (true) {
    const json& page = (*body)["page"];
    if (!page.is_object() || !page.contains("text") || !page["text"].is_string())
      return Broken("a page must carry its text");
    const std::int64_t offset = IntegerOr(page, "offset", -1);
    const std::int64_t next = IntegerOr(page, "next_offset", -1);
    const std::int64_t bytes = IntegerOr(page, "bytes", -1);
    if (bytes > max_bytes)
      return Broken("a result of " + std::to_string(bytes) + " bytes is over the limit of " +
                    std::to_string(max_bytes) + " bytes");
    if (offset != static_cast<std::int64_t>(text.size()))
      return Broken("the page at byte " + std::to_string(offset) + " does not follow byte " +
                    std::to_string(text.size()));
    text += page["text"].get_ref<const std::string&>();
    if (next != static_cast<std::int64_t>(text.size()) || next > bytes)
      return Broken("next_offset " + std::to_string(next) + " does not match the text");
    if (next == bytes) break;
    // An empty page before the end would ask for the same offset forever.
    if (next == offset) return Broken("a page made no progress at byte " + std::to_string(next));
    body = call(next);
    if (!body) return {FetchedResult::Outcome::kNoReply, json(), ""};
  }
  json document = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded()) return Broken("the assembled result is not JSON");
  return {FetchedResult::Outcome::kComplete, std::move(document), ""};
}

}  // namespace foid::transport
