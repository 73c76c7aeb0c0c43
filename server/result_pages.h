#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

#include "server/store/job_records.h"
#include "server/store/stored_documents.h"

namespace foid::server {

// A `result` reply is one DDS sample, so a result document that is larger than a reply may be
// (a 10^7-sample simulation is ~700 MB) is sent as pages the client fetches one by one:
//   request {"job": ID, "offset": B}  →  reply {"job": ID, "page": {"offset": B,
//            "next_offset": B', "bytes": TOTAL, "text": "<bytes B..B' of the document>"}}
// The client concatenates the texts until next_offset = bytes, then parses the document.
// Offsets are byte offsets of the stored text; a page ends on a UTF-8 character boundary.

/// The largest reply body any page makes (4 MiB, the text escaped as a JSON string included).
inline constexpr std::size_t kMaxResultReplyBytes = std::size_t{4} << 20;

/// How much of the document a page carries before escaping (3 MiB): JSON text escapes to
/// little more (only `"` and `\` grow, to two bytes); a page whose escaped form would still
/// exceed kMaxResultReplyBytes is cut shorter.
inline constexpr std::size_t kResultPageTextBytes = std::size_t{3} << 20;

/// The reply body of `result` for a finished job. Without `offset`: the whole document when
/// it fits in one reply, else its first page. With `offset`: the page that starts there.
/// Throws InvalidArgument (field "offset") for an offset outside [0, bytes] or inside a
/// UTF-8 character.
nlohmann::json ResultReplyBody(store::StoredDocuments documents, const store::JobRecord& job,
                               std::optional<std::int64_t> offset);

}  // namespace foid::server
