#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "proto/reply_status.h"

namespace foid::client {

/// One daemon's decoded reply to a call that went to every daemon.
struct DaemonReply {
  transport::ReplyStatus status = transport::ReplyStatus::kOk;
  nlohmann::json body;
};

/// How the client makes several daemons look like one service (docs/service.md "Several daemons").
/// Pure functions of the replies, keyed by daemon id.

/// A call about one job (status, result, cancel): the job lives on one daemon, the others say
/// not found. The daemon whose reply is anything but kNotFound (the first by id if, against
/// odds of 2^-64 per pair of job ids, two hold the id); if every one said not found, the first.
/// Returns that daemon's id; `replies` must not be empty.
std::string OwnerReply(const std::map<std::string, DaemonReply>& replies);

/// `list` and `query` pages from each daemon, each asked for its first `offset + limit` rows,
/// merged as one daemon would order them (newest created_at first, then job id descending),
/// cut to [offset, offset + limit); each row gains "daemon": its daemon's id, "total" is the
/// sum. A daemon whose reply is not kOk is not merged: its reply is returned as it came
/// (the first such by id), so an invalid query fails as it would with one daemon.
DaemonReply MergePages(const std::map<std::string, DaemonReply>& replies, int offset, int limit);

/// `health` of each daemon: the first daemon's document as one daemon gives it, plus
/// "daemons": every daemon's health (sorted by id), and "service": their jobs and workers
/// summed. Only kOk replies count; none: the first reply as it came.
DaemonReply MergeHealth(const std::map<std::string, DaemonReply>& replies);

}  // namespace foid::client
