#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "client/command_error.h"
#include "client/exit_codes.h"
#include "proto/daemon_presence.h"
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
  /// submit: the id of the daemon to submit to (`foid submit --daemon`); empty: the least
  /// loaded live daemon. prune, backup: the daemon whose database they act on; empty: the
  /// only live one.
  std::string daemon;
};

/// No daemon answered: none runs on the domain, or it is on another domain or network
/// configuration (CYCLONEDDS_URI). Field "foidd", exit code 5.
class NoDaemonError : public CommandError {
 public:
  explicit NoDaemonError(std::string rule) : CommandError("foidd", std::move(rule), kExitNoDaemon) {}
};

/// A decoded reply.
struct ServiceReply {
  transport::ReplyStatus status = transport::ReplyStatus::kOk;
  nlohmann::json body;
  std::string daemon{};  ///< the daemon that answered (for a job: the one holding it)
};

/// One client's connection to the service: a participant, a request client and the directory
/// of live daemons (their announcements), waiting for them to be discovered before the first
/// call. Several daemons look like one service (docs/service.md "Several daemons"): a submit goes to
/// one live daemon (ConnectionOptions::daemon, else the least loaded); status, result and
/// cancel to every daemon, answered by the one holding the job (remembered for the next
/// calls); list, query and health to every daemon, their replies merged (client/daemon_merge.h).
class ServiceConnection {
 public:
  explicit ServiceConnection(const ConnectionOptions& options);

  /// Calls `method` with a JSON body; throws NoDaemonError if no reply came within the
  /// timeout, a CommandError with the field "permissions" and exit code 7 (before looking for
  /// the daemon) if this identity may not send it. request_id empty: a fresh UUID.
  ServiceReply Call(const std::string& method, const nlohmann::json& body,
                    const std::string& request_id = "");
  /// The same with a body that is already JSON text (a spec file sent as it is).
  ServiceReply CallWithText(const std::string& method, const std::string& body,
                            const std::string& request_id = "");

  const transport::Participant& participant() const { return participant_; }
  std::string DomainDescription() const;

 private:
  void EnsureService();
  std::string SubmitTarget();
  // prune and backup act on one daemon's database: --daemon's, or the only live one.
  std::string MaintenanceTarget();
  std::vector<std::string> LiveIds() const;
  ServiceReply CallOne(const std::string& target, const std::string& method,
                       const std::string& body, const std::string& request_id);
  std::map<std::string, ServiceReply> CallEach(const std::string& method, const std::string& body,
                                               const std::string& request_id);
  ServiceReply CallAboutJob(const std::string& method, const std::string& body,
                            const std::string& request_id);
  ServiceReply CallForPage(const std::string& method, const std::string& body,
                           const std::string& request_id);
  [[noreturn]] void ThrowNoAnswer(const std::string& method) const;

  ConnectionOptions options_;
  transport::Participant participant_;
  transport::RequestClient client_;
  transport::DaemonDirectory directory_;
  std::map<std::string, std::string> owners_;  // job id → daemon id, as learnt from replies
  bool service_seen_ = false;
};

}  // namespace foid::client
