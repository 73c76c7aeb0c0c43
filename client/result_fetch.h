#pragma once

#include <string>

#include "client/service_connection.h"

namespace foid::client {

/// Asks foidd for a finished job's result and, when the daemon sends it in pages (a result
/// larger than one reply, server/result_pages.h), fetches every page and assembles the
/// document, so the caller always gets the whole of it in `body`. A reply that is not a
/// result (not found, not finished, an error) is returned as it came. A page sequence that
/// does not fit together (a gap, no progress, text that is not JSON) is an internal error.
ServiceReply FetchResult(ServiceConnection& connection, const std::string& job_id);

}  // namespace foid::client
