#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "proto/participant.h"
#include "proto/reply_status.h"
#include "proto/request_client.h"

namespace foid::client {

/// How the client reaches foidd.
struct ConnectionOptions {
  std::optional<std::uint32_t> domain_id;  ///< Unset: CYCLONEDDS_URI's domain (default 0).
  double timeout_s = 10.0;                 ///< For discovering the daemon and for each call.
  /// Non-empty: a DDS Security identity folder (`foid security init|add-client`).
  std::string security_folder;
};

/// No daemon answered: none runs on the domain, or it is on another domain or network
/// configuration (CYCLONEDDS_URI).
class NoDaemonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A decoded reply.
struct ServiceReply {
  transport::ReplyStatus status = transport::ReplyStatus::kOk;
  nlohmann::json body;
};

/// One client's connection to foidd: a participant and a request client, waiting for the
/// daemon to be discovered before the first call.
class ServiceConnection {
 public:
  explicit ServiceConnection(const ConnectionOptions& options);

  /// Calls `method` with a JSON body; throws NoDaemonError if no reply came within the
  /// timeout, transport::NotPermittedError (before looking for the daemon) if this identity
  /// may not send it. request_id empty: a fresh UUID.
  ServiceReply Call(const std::string& method, const nlohmann::json& body,
                    const std::string& request_id = "");
  /// The same with a body that is already JSON text (a spec file sent as it is).
  ServiceReply CallWithText(const std::string& method, const std::string& body,
                            const std::string& request_id = "");

  const transport::Participant& participant() const { return participant_; }
  std::string DomainDescription() const;

 private:
  void EnsureService();

  ConnectionOptions options_;
  transport::Participant participant_;
  transport::RequestClient client_;
  bool service_seen_ = false;
};

}  // namespace foid::client
