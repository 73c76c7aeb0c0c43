#include "client/service_connection.h"

#include <cstdlib>

#include "core/invalid_argument.h"
#include "core/job/json_text.h"
#include "proto/uuid.h"

namespace foid::client {
namespace {

std::chrono::milliseconds Milliseconds(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
}

}  // namespace

ServiceConnection::ServiceConnection(const ConnectionOptions& options)
    : options_(options),
      participant_(options.domain_id, options.security_folder),
      client_(participant_, transport::RandomUuid()) {}

std::string ServiceConnection::DomainDescription() const {
  std::string text = options_.domain_id ? "DDS domain " + std::to_string(*options_.domain_id)
                                        : std::string("the default DDS domain");
  const char* uri = std::getenv("CYCLONEDDS_URI");
  text += uri && *uri ? std::string(" (CYCLONEDDS_URI=") + uri + ")"
                      : std::string(" (CYCLONEDDS_URI unset)");
  // A secured daemon does not answer a client whose identity it cannot authenticate.
  text += options_.security_folder.empty()
              ? std::string(" without DDS Security")
              : " with the DDS Security identity " + options_.security_folder;
  return text;
}

void ServiceConnection::EnsureService() {
  if (service_seen_) return;
  if (!client_.WaitForService(Milliseconds(options_.timeout_s))) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", options_.timeout_s);
    throw NoDaemonError("no foidd answered on " + DomainDescription() + " within " + seconds +
                        " s: start one with `foidd --db foid.sqlite`, or pass the daemon's "
                        "--domain and CYCLONEDDS_URI (a secured foidd answers only identities of its "
                        "own CA that are not revoked: --security)");
  }
  service_seen_ = true;
}

ServiceReply ServiceConnection::Call(const std::string& method, const nlohmann::json& body,
                                     const std::string& request_id) {
  return CallWithText(method, body.dump(), request_id);
}

ServiceReply ServiceConnection::CallWithText(const std::string& method, const std::string& body,
                                             const std::string& request_id) {
  client_.CheckPermitted(method);  // a viewer's submit: exit 7 at once, daemon or none
  EnsureService();
  const std::string id = request_id.empty() ? transport::RandomUuid() : request_id;
  const std::optional<transport::ReplyMessage> reply =
      client_.Call(id, method, body, Milliseconds(options_.timeout_s));
  if (!reply) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", options_.timeout_s);
    throw NoDaemonError("foidd did not answer the " + method + " request within " + seconds +
                        " s on " + DomainDescription() + " (it may be busy or stopping; "
                        "a submit can be resent safely)");
  }
  ServiceReply decoded;
  decoded.status = reply->status;
  // Bounded like a request body: whatever answers on the domain may not be foidd.
  try {
    decoded.body = ParseJsonText(reply->body, "reply");
  } catch (const InvalidArgument& error) {
    decoded.status = transport::ReplyStatus::kInternalError;
    decoded.body = ErrorDocument("reply", std::string("the daemon sent a body that is not "
                                                      "bounded JSON: ") + error.what());
  }
  return decoded;
}

}  // namespace foid::client
