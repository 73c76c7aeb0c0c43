#include "server/result_pages.h"

#include <string>

#include "core/invalid_argument.h"
#include "server/job_views.h"

namespace foid::server {
namespace {

using nlohmann::json;

bool IsContinuationByte(char byte) { return (static_cast<unsigned char>(byte) & 0xC0u) == 0x80u; }

// Bytes of the UTF-8 sequence that `lead` starts (1 for ASCII or a stray byte).
std::size_t SequenceLength(char lead) {
  const auto byte = static_cast<unsigned char>(lead);
  if (byte >= 0xF0u) return 4;
  if (byte >= 0xE0u) return 3;
  if (byte >= 0xC0u) return 2;
  return 1;
}

// The length of the longest prefix of `text` that does not end inside a UTF-8 sequence.
std::size_t WholeCharacters(const std::string& text) {
  std::size_t lead = text.size();
  while (lead > 0 && text.size() - lead < 4 && IsContinuationByte(text[lead - 1])) --lead;
  if (lead == 0) return text.size();
  const std::size_t start = lead - 1;
  return text.size() - start < SequenceLength(text[start]) ? start : text.size();
}

json Page(const std::string& job_id, std::int64_t offset, std::int64_t total, std::string text) {
  const auto next = offset + static_cast<std::int64_t>(text.size());
  return {{"job", job_id},
          {"page",
           {{"offset", offset}, {"next_offset", next}, {"bytes", total}, {"text", std::move(text)}}}};
}

}  // namespace

json ResultReplyBody(store::StoredDocuments documents, const store::JobRecord& job,
                     std::optional<std::int64_t> offset) {
  const std::int64_t total = documents.ResultBytes(job.id);
  if (total == 0) {
    // No stored document (cancelled, or failed before any unit ran): a small one from the record.
    Require(offset.value_or(0) == 0, "offset", "must be 0: this result is one page");
    return JobResultJson(job);
  }
  if (!offset && static_cast<std::size_t>(total) <= kResultPageTextBytes) {
    const json document = json::parse(documents.ReadResultRange(job.id, 0, kResultPageTextBytes));
    if (document.dump().size() <= kMaxResultReplyBytes) return document;
  }
  const std::int64_t start = offset.value_or(0);
  Require(start >= 0 && start <= total, "offset",
          "must be from 0 to the result's " + std::to_string(total) + " bytes (got " +
              std::to_string(start) + ")");
  for (std::size_t length = kResultPageTextBytes;; length /= 2) {
    std::string text = documents.ReadResultRange(job.id, start, length);
    Require(text.empty() || !IsContinuationByte(text.front()), "offset",
            "must be the next_offset of an earlier page (it falls inside a UTF-8 character)");
    if (start + static_cast<std::int64_t>(text.size()) < total) text.resize(WholeCharacters(text));
    json page = Page(job.id, start, total, std::move(text));
    // At most 2 bytes per byte of text: one or two halvings at worst.
    if (page.dump().size() <= kMaxResultReplyBytes) return page;
  }
}

}  // namespace foid::server
