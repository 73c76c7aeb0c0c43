#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "proto/reply_status.h"

namespace foid::transport {

// The topics of foid's request-reply service (types in proto/foid.idl).
inline constexpr const char* kRequestTopic = "foid_request";
// The methods that change jobs (submit, cancel) travel on a topic of their own, so that DDS
// Security's permissions can let a viewer publish reads but not these (docs/service.md "DDS Security").
inline constexpr const char* kControlTopic = "foid_control";
inline constexpr const char* kReplyTopic = "foid_reply";
inline constexpr const char* kJobEventTopic = "foid_job_event";
// Each daemon's announcement (keyed by daemon id): who serves on the domain, with what load.
inline constexpr const char* kDaemonTopic = "foid_daemon";

// The largest request or reply body the service accepts. The transport carries larger ones
// (so that the daemon can refuse them with a reply); enforcing the limit is the daemon's job.
inline constexpr std::size_t kMaxBodyBytes = 16u << 20;  // 16 MiB
// The most daemon ids an announcement's peer list is read with, as many as a directory reads
// announcements (proto/daemon_presence.cc).
inline constexpr std::size_t kMaxAnnouncedPeers = 1024;

// Plain C++ copies of foid.idl's types. DDS strings are NUL-terminated, so writing a field
// that contains a NUL byte is refused (std::invalid_argument) rather than silently cut.
// True for the methods carried on kControlTopic: those that change what the daemon holds
// (under DDS Security only a submitter may publish there).
inline bool IsControlMethod(std::string_view method) {
  return method == "submit" || method == "cancel" || method == "prune" || method == "backup" ||
         method == "campaign_start" || method == "campaign_add";
}

struct RequestMessage {
  std::string request_id;  // a UUID chosen by the client, resent unchanged
  std::string client_id;
  std::string method;      // submit | status | result | list | query | cancel | health
  std::string body;        // JSON
  // Not on the wire: set by RequestServer to the topic the request was read from.
  bool on_control_topic = false;
  std::string target{};    // the daemon addressed; empty: any ({} : no -Wextra warning)
  // Not on the wire: set by RequestServer to the DDS participant that wrote the request (its
  // GUID in hex), which a client cannot choose as it chooses client_id. Empty: unknown.
  std::string sender{};
};

struct ReplyMessage {
  std::string request_id;  // the request answered
  std::string client_id;   // the requesting client (its reply reader filters on this)
  ReplyStatus status = ReplyStatus::kOk;
  std::string error;       // "field: rule" when status != kOk
  std::string body;        // JSON
  std::string daemon{};    // the answering daemon's id (RequestServer sets it)
};

struct JobEventMessage {
  std::string job_id;      // key
  std::string state;       // queued | running | done | failed | cancelled
  double progress = 0.0;   // 0..1
  std::string message;
};

struct DaemonAnnouncementMessage {
  std::string id;          // key: the daemon id (foidd --daemon-id)
  std::string host;
  int workers = 0;
  int queue_length = 0;    // queued jobs
  int running = 0;         // running jobs
  std::string version;
  double started = 0;      // unix seconds
  // The daemons it sees alive, itself included, once its discovery settled; empty before
  // (and when another writer sent more than kMaxAnnouncedPeers: no usable list).
  std::vector<std::string> peers{};
};

}  // namespace foid::transport
