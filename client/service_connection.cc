#include "client/service_connection.h"

#include <algorithm>
#include <cstdlib>
#include <random>

#include "client/client_participant.h"
#include "client/daemon_merge.h"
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
      participant_(CreateClientParticipant(options.domain_id, options.security_folder)),
      client_(participant_, transport::RandomUuid()),
      directory_(participant_) {}

std::string ServiceConnection::DomainDescription() const {
  // Without --domain, the domain is CYCLONEDDS_URI's (0 unless it sets one): named as joined.
  std::string text = "DDS domain " + std::to_string(participant_.domain_id()) +
                     (options_.domain_id ? " (" : " (the default: ");
  const char* uri = std::getenv("CYCLONEDDS_URI");
  text += uri && *uri ? std::string("CYCLONEDDS_URI=") + uri + ")" : std::string("CYCLONEDDS_URI unset)");
  // A secured daemon does not answer a client whose identity it cannot authenticate.
  text += options_.security_folder.empty()
              ? std::string(" without DDS Security")
              : " with the DDS Security identity " + options_.security_folder;
  return text;
}

void ServiceConnection::EnsureService() {
  if (service_seen_) return;
  const auto timeout = Milliseconds(options_.timeout_s);
  if (!client_.WaitForService(timeout) ||
      directory_.WaitForDaemons(timeout) == transport::DaemonsFound::kNone) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", options_.timeout_s);
    throw NoDaemonError("no foidd answered on " + DomainDescription() + " within " + seconds +
                        " s: start one with `foidd --db foid.sqlite`, or pass the daemon's "
                        "--domain and CYCLONEDDS_URI (a secured foidd answers only identities of its "
                        "own CA that are not revoked: --security)");
  }
  service_seen_ = true;
}

std::vector<std::string> ServiceConnection::LiveIds() const {
  std::vector<std::string> ids;
  for (const transport::DaemonAnnouncementMessage& daemon : directory_.Live()) ids.push_back(daemon.id);
  return ids;
}

std::string ServiceConnection::MaintenanceTarget() {
  if (!options_.daemon.empty()) return SubmitTarget();  // checks that it is live
  const std::vector<transport::DaemonAnnouncementMessage> live = directory_.Live();
  if (live.size() <= 1) return live.empty() ? "" : live.front().id;
  std::string names;
  for (const auto& daemon : live) names += (names.empty() ? "" : ", ") + daemon.id;
  throw InvalidArgument("--daemon", "must name the daemon whose database this is for when several "
                                    "are live (live: " + names + ")");
}

std::string ServiceConnection::SubmitTarget() {
  const std::vector<transport::DaemonAnnouncementMessage> live = directory_.Live();
  if (!options_.daemon.empty()) {
    std::string names;
    for (const auto& daemon : live) {
      if (daemon.id == options_.daemon) return daemon.id;
      names += (names.empty() ? "" : ", ") + daemon.id;
    }
    throw InvalidArgument("--daemon", "must be the id of a live daemon (got \"" + options_.daemon +
                                          "\"; live: " + (names.empty() ? "none" : names) + ")");
  }
  // The least loaded: fewest queued and running jobs per worker. Equal loads are common (idle
  // daemons, or a burst of submits between two announcements, server/daemon.cc): one of them
  // at random, so that a burst spreads instead of piling onto the first id.
  const auto load = [](const transport::DaemonAnnouncementMessage& daemon) {
    return (daemon.queue_length + daemon.running) / static_cast<double>(std::max(1, daemon.workers));
  };
  double least = 0;
  std::vector<std::string> candidates;
  for (const auto& daemon : live) {
    if (candidates.empty() || load(daemon) < least) {
      least = load(daemon);
      candidates.assign(1, daemon.id);
    } else if (load(daemon) == least) {
      candidates.push_back(daemon.id);
    }
  }
  if (candidates.empty()) ThrowNoAnswer("submit");
  if (candidates.size() == 1) return candidates[0];
  std::random_device random;
  return candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(random)];
}

void ServiceConnection::ThrowNoAnswer(const std::string& method) const {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%g", options_.timeout_s);
  throw NoDaemonError("foidd did not answer the " + method + " request within " + seconds +
                      " s on " + DomainDescription() + " (it may be busy or stopping; "
                      "a submit can be resent safely)");
}

namespace {

ServiceReply Decode(const transport::ReplyMessage& reply) {
  ServiceReply decoded;
  decoded.status = reply.status;
  decoded.daemon = reply.daemon;
  // Bounded like a request body: whatever answers on the domain may not be foidd.
  try {
    decoded.body = ParseJsonText(reply.body, "reply");
  } catch (const InvalidArgument& error) {
    decoded.status = transport::ReplyStatus::kInternalError;
    decoded.body = ErrorDocument("reply", std::string("the daemon sent a body that is not "
                                                      "bounded JSON: ") + error.what());
  }
  return decoded;
}

}  // namespace

ServiceReply ServiceConnection::CallOne(const std::string& target, const std::string& method,
                                        const std::string& body, const std::string& request_id) {
  const std::optional<transport::ReplyMessage> reply = client_.Call(
      request_id, method, body, Milliseconds(options_.timeout_s), std::chrono::milliseconds(1000),
      target);
  if (!reply) ThrowNoAnswer(method);
  return Decode(*reply);
}

std::map<std::string, ServiceReply> ServiceConnection::CallEach(const std::string& method,
                                                                const std::string& body,
                                                                const std::string& request_id) {
  std::map<std::string, ServiceReply> decoded;
  for (const auto& [daemon, reply] : client_.CallEach(request_id, method, body,
                                                      Milliseconds(options_.timeout_s),
                                                      [this] { return LiveIds(); }))
    decoded.emplace(daemon, Decode(reply));
  if (decoded.empty()) ThrowNoAnswer(method);
  return decoded;
}

namespace {

std::map<std::string, DaemonReply> ForMerge(const std::map<std::string, ServiceReply>& replies) {
  std::map<std::string, DaemonReply> merged;
  for (const auto& [daemon, reply] : replies) merged.emplace(daemon, DaemonReply{reply.status, reply.body});
  return merged;
}

}  // namespace

ServiceReply ServiceConnection::CallAboutJob(const std::string& method, const std::string& body,
                                             const std::string& request_id) {
  const nlohmann::json parsed = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  // A campaign's id is the id of its first job, which the daemon holding it answers for.
  const std::string job = !parsed.is_object()           ? ""
                          : parsed.contains("campaign") ? parsed.value("campaign", "")
                                                        : parsed.value("job", "");
  if (const auto owner = owners_.find(job); owner != owners_.end()) {
    const std::vector<std::string> live = LiveIds();
    if (std::find(live.begin(), live.end(), owner->second) != live.end())
      return CallOne(owner->second, method, body, request_id);
  }
  const std::map<std::string, ServiceReply> replies = CallEach(method, body, request_id);
  const ServiceReply& chosen = replies.at(OwnerReply(ForMerge(replies)));
  if (chosen.status != transport::ReplyStatus::kNotFound && !job.empty()) owners_[job] = chosen.daemon;
  return chosen;
}

ServiceReply ServiceConnection::CallForPage(const std::string& method, const std::string& body,
                                            const std::string& request_id) {
  nlohmann::json parsed = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  const std::vector<std::string> live = LiveIds();
  const auto stamped = [](ServiceReply reply) {
    if (reply.status == transport::ReplyStatus::kOk && reply.body.contains("jobs"))
      for (nlohmann::json& row : reply.body["jobs"]) row["daemon"] = reply.daemon;
    return reply;
  };
  // One daemon, or a body the daemons will refuse anyway: sent as it is.
  if (live.size() <= 1 || !parsed.is_object() ||
      !parsed.value("limit", nlohmann::json(20)).is_number_integer() ||
      !parsed.value("offset", nlohmann::json(0)).is_number_integer())
    return stamped(CallOne(live.size() == 1 ? live[0] : "", method, body, request_id));
  const int limit = parsed.value("limit", 20), offset = parsed.value("offset", 0);
  // Each daemon's first offset + limit rows hold the merged page's rows.
  Require(offset >= 0 && static_cast<long long>(offset) + limit <= 1000, "offset",
          "offset + limit must be at most 1000 when several daemons serve (got " +
              std::to_string(static_cast<long long>(offset) + limit) + ")");
  parsed["limit"] = offset + limit;
  parsed["offset"] = 0;
  const DaemonReply merged =
      MergePages(ForMerge(CallEach(method, parsed.dump(), request_id)), offset, limit);
  return ServiceReply{merged.status, merged.body, ""};
}

ServiceReply ServiceConnection::Call(const std::string& method, const nlohmann::json& body,
                                     const std::string& request_id) {
  return CallWithText(method, body.dump(), request_id);
}

ServiceReply ServiceConnection::CallWithText(const std::string& method, const std::string& body,
                                             const std::string& request_id) {
  try {
    client_.CheckPermitted(method);  // a viewer's submit: exit 7 at once, daemon or none
  } catch (const transport::NotPermittedError& error) {
    throw CommandError("permissions", error.what(), kExitNotPermitted);
  }
  EnsureService();
  const std::string id = request_id.empty() ? transport::RandomUuid() : request_id;
  if (method == "submit" || method == "campaign_start") return CallOne(SubmitTarget(), method, body, id);
  if (method == "status" || method == "result" || method == "cancel" || method == "campaign_add" ||
      method == "campaign_show")
    return CallAboutJob(method, body, id);
  if (method == "list" || method == "query") return CallForPage(method, body, id);
  if (method == "prune" || method == "backup") return CallOne(MaintenanceTarget(), method, body, id);
  if (method == "health") {
    const DaemonReply merged = MergeHealth(ForMerge(CallEach(method, body, id)));
    return ServiceReply{merged.status, merged.body, ""};
  }
  return CallOne("", method, body, id);
}

}  // namespace foid::client
