#pragma once

#include <string>

namespace foid::server {

/// Opens `path` for appending (created 0640 if missing) and puts it on fd 2, where the
/// process's Logger writes and foidd's workers (which inherit fd 2) print. Called again after
/// the file was renamed (logrotate, then SIGHUP: docs/service.md "Logs"), it starts a new file
/// at `path`. Throws std::runtime_error naming the path and the reason; fd 2 is then unchanged.
void OpenLogFile(const std::string& path);

}  // namespace foid::server
