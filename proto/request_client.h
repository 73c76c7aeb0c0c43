#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "proto/participant.h"
#include "proto/wire_messages.h"

namespace foid::transport {

// A submit or cancel from a participant whose DDS Security permissions do not let it publish on
// kControlTopic (a viewer).
class NotPermittedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A client's end of the service. Submit and cancel go out on kControlTopic, every other
// method on kRequestTopic (wire_messages.h). Its reply reader is filtered to its own client_id, so it never
// holds another client's replies. One thread at a time per client; destroy it before its
// Participant.
class RequestClient {
 public:
  // client_id: unique per client, e.g. RandomUuid().
  RequestClient(const Participant& participant, std::string client_id);
  ~RequestClient();
  RequestClient(RequestClient&&) noexcept;
  RequestClient& operator=(RequestClient&&) noexcept;

  const std::string& client_id() const;

  // True once the request writers have matched a reader and the reply reader a writer (a daemon
  // is there); false if that did not happen within `timeout`. Matching is seen from this side:
  // the daemon may discover this client a moment later, which Call's resending covers.
  bool WaitForService(std::chrono::milliseconds timeout);

  // Throws NotPermittedError if this participant may not send `method` (a submit or cancel
  // without a kControlTopic writer); known locally, before any daemon is found.
  void CheckPermitted(const std::string& method) const;

  // Sends a request with a fresh UUID request_id and waits for the reply with that id. If none
  // arrives within resend_interval (once more for every 2 MiB of body, so a 16 MiB submit is
  // resent every 9 intervals), the same request (same id) is written again, until `timeout`
  // passes: std::nullopt. A submit or cancel when this participant may not publish
  // on kControlTopic throws NotPermittedError without sending anything. Replies to earlier
  // calls that arrive late are discarded. A write held up by flow control for longer than 1 s
  // is retried at the next resend, so the call may overrun `timeout` by up to 1 s. Throws
  // DdsError if DDS fails otherwise.
  std::optional<ReplyMessage> Call(
      const std::string& method, const std::string& body, std::chrono::milliseconds timeout,
      std::chrono::milliseconds resend_interval = std::chrono::milliseconds(1000));

  // The same with a request_id chosen by the caller (to resend a call across restarts of the
  // client, or to prove that the daemon treats duplicates idempotently), addressed to the
  // daemon with id `target` (empty: any daemon; the first reply is returned).
  std::optional<ReplyMessage> Call(
      const std::string& request_id, const std::string& method, const std::string& body,
      std::chrono::milliseconds timeout,
      std::chrono::milliseconds resend_interval = std::chrono::milliseconds(1000),
      const std::string& target = "");

  // One call to every daemon: sent once with an empty target (resent while some expected
  // daemon has not answered), and the replies collected by the answering daemon's id until
  // every id that `expected()` returns has answered or `timeout` passes. expected() is asked
  // again at each wake-up, so a daemon that dies during the call (its announcement no longer
  // alive) stops being waited for. Replies of daemons not expected are kept too.
  std::map<std::string, ReplyMessage> CallEach(
      const std::string& request_id, const std::string& method, const std::string& body,
      std::chrono::milliseconds timeout, const std::function<std::vector<std::string>()>& expected,
      std::chrono::milliseconds resend_interval = std::chrono::milliseconds(1000));

 private:
  // Writes the request (again at each resend_interval) and hands each reply with its id to
  // on_reply until on_reply or done_without_reply returns true, or `timeout` passes.
  void Exchange(const std::string& request_id, const std::string& method, const std::string& body,
                const std::string& target, std::chrono::milliseconds timeout,
                std::chrono::milliseconds resend_interval,
                const std::function<bool(ReplyMessage)>& on_reply,
                const std::function<bool()>& done_without_reply);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foid::transport
