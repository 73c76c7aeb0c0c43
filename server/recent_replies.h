#pragma once

#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include "proto/wire_messages.h"

namespace foid::server {

/// The invalid-request replies foidd sent lately, by request: a client resends an unanswered request
/// (same id) every second, so a body that takes long to refuse (a 16 MiB spec with a bad
/// field) would otherwise be parsed again for every copy that queued up meanwhile, and hold up
/// every request behind them. Invalid input stays invalid, so the same answer is right; other
/// replies are not kept: accepted submits are found by request id in the store, internal
/// errors may pass on a retry, and the rest are cheap to recompute (and may be large).
///
/// Bounded: at most `capacity` entries, each kept for `lifetime` as `now` tells time (the
/// steady clock; a test passes a clock it advances itself). Thread-safe (the request front and
/// the admission queue both answer requests).
class RecentReplies {
 public:
  using Clock = std::chrono::steady_clock;

  explicit RecentReplies(std::size_t capacity = 1024,
                         std::chrono::seconds lifetime = std::chrono::seconds(120),
                         std::function<Clock::time_point()> now = Clock::now);

  /// The reply remembered for this request id and client, if any.
  std::optional<transport::ReplyMessage> Find(const std::string& request_id,
                                              const std::string& client_id);
  /// Remembers an invalid-request reply (any other status is ignored).
  void Remember(const transport::ReplyMessage& reply);
  /// Remembers the reply whatever its status: for requests that must not run twice (a
  /// resent prune would remove the next batch unreported, a resent backup find its own file).
  void RememberAnyStatus(const transport::ReplyMessage& reply);

 private:
  struct Entry {
    transport::ReplyMessage reply;
    Clock::time_point expires;
  };
  void Expire(Clock::time_point now);

  std::mutex mutex_;
  std::size_t capacity_;
  std::chrono::seconds lifetime_;
  std::function<Clock::time_point()> now_;
  std::unordered_map<std::string, Entry> replies_;  // key: client id, NUL, request id
  std::deque<std::string> order_;                   // keys, oldest first
};

}  // namespace foid::server
