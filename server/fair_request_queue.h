#pragma once

#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "proto/wire_messages.h"

namespace foid::server {

/// How much of foidd's request front one sender (a DDS participant) may take.
struct FairnessLimits {
  /// Requests held for one sender while earlier ones are served; more are dropped unanswered
  /// (a `foid` client resends every second, so nothing it was promised is lost).
  std::size_t queued_per_sender = 256;
  /// Requests served per second to a sender with a backlog (more than one request waiting),
  /// sustained, and in a burst. A sender with one request waiting is served in its turn
  /// whatever its rate: a client that waits for each reply before it asks again (every `foid`
  /// command, a benchmark's back-to-back round trips) is never slowed, only a flood is.
  double served_per_second = 2000;
  double burst = 2000;
  /// Request bytes (bodies) held for all senders together; when full, the sender holding the
  /// most gives up its newest request first.
  std::size_t queued_bytes = 4 * transport::kMaxBodyBytes;
};

/// The request front's admission between senders: each sender's requests wait in a bounded
/// queue of their own, and the senders are served in turn (round robin), each with a backlog at
/// most at its rate. A participant that floods foidd therefore waits behind itself only: a request from
/// anyone else is served after at most one request of each other sender with work queued.
///
/// Not thread-safe: the request front's thread owns it. `now` is injectable for tests.
class FairRequestQueue {
 public:
  using Clock = std::chrono::steady_clock;

  explicit FairRequestQueue(FairnessLimits limits = {},
                            std::function<Clock::time_point()> now = Clock::now);

  /// Queues a request behind its sender's (request.sender) earlier ones. Returns false when it
  /// was dropped: its sender's queue is full, or every byte is held and its sender holds the
  /// most. Another sender's newest request may be dropped in its place (counted to that one).
  bool Add(transport::RequestMessage request);

  /// The next request to serve: the next sender in turn that has a request and a token.
  /// nullopt when no sender may be served now (see ReadyIn).
  std::optional<transport::RequestMessage> Next();

  /// How long until Next can return a request: zero if now, nullopt if nothing is queued.
  std::optional<Clock::duration> ReadyIn() const;

  /// Log lines, each once per spell: a sender whose requests began to be dropped, and the
  /// count dropped once its queue has drained and a second has passed without a drop (the
  /// spell's end; a flood that arrives in waves is one spell). Taken lines are cleared.
  std::vector<std::string> TakeNotices();

  std::size_t queued() const { return queued_requests_; }
  /// Senders it keeps state for (bounded: idle ones are forgotten past a few thousand).
  std::size_t tracked_senders() const { return senders_.size(); }

 private:
  struct Sender {
    std::deque<transport::RequestMessage> requests;
    std::size_t bytes = 0;
    double tokens = 0;
    Clock::time_point refilled_at{};
    std::size_t dropped_in_spell = 0;  // > 0: a spell of drops is open
    Clock::time_point last_drop{};
  };

  // The sender's tokens at `now`: refilled at its rate since refilled_at, at most the burst.
  double TokensAt(const Sender& sender, Clock::time_point now) const;
  void Drop(const std::string& name, Sender& sender, const std::string& reason);
  // Frees the newest request of the sender holding the most bytes, unless that is `adding`.
  bool EvictForBytes(const std::string& adding);
  void ForgetIdleSenders();

  FairnessLimits limits_;
  std::function<Clock::time_point()> now_;
  std::map<std::string, Sender> senders_;
  std::deque<std::string> turns_;  // senders with requests queued, in serving order
  std::set<std::string> open_spells_;
  std::size_t queued_requests_ = 0;
  std::size_t queued_bytes_ = 0;
  std::vector<std::string> notices_;
};

}  // namespace foid::server
