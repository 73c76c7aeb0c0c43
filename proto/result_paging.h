#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace foid::transport {

// The client side of foidd's paged `result` (server/result_pages.h): a result larger than one
// reply comes as pages {"page": {"offset", "next_offset", "bytes", "text"}} fetched one by one.
// One loop for every reader (the client's FetchResult, the spread coordinator's part results),
// so the rules a page sequence must keep are checked in one place.

/// Sends one `result` request for the bytes from `offset` (0: the first request, which carries
/// no offset) and returns the reply's body, or nothing when there is no result to page through
/// (no reply, an error status); the caller keeps why.
using ResultPageCall = std::function<std::optional<nlohmann::json>(std::int64_t offset)>;

/// What FetchResultPages ended with.
struct FetchedResult {
  enum class Outcome {
    kComplete,  ///< `document` is the result: assembled from its pages, or the one unpaged body
    kNoReply,   ///< a call returned nothing (the first or a later page); nothing assembled
    kBroken,    ///< the pages do not fit together; `rule` says how
  };
  Outcome outcome = Outcome::kComplete;
  nlohmann::json document;
  std::string rule;
};

/// Calls `call` for the first reply and, while it is paged, for each next page; checks that
/// each page starts where the text so far ends, moves forward, stays within `bytes`, and that
/// `bytes` is at most `max_bytes`; parses the assembled text (not JSON: kBroken).
FetchedResult FetchResultPages(const ResultPageCall& call,
                               std::int64_t max_bytes = std::numeric_limits<std::int64_t>::max());

}  // namespace foid::transport
