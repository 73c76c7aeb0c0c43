#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "client/command_error.h"
#include "client/service_connection.h"

namespace foid::client {

/// The result could not be had: no such file or job, not JSON, not finished, failed, or
/// foidd refused; the exit code says which (client/exit_codes.h).
class ResultSourceError : public CommandError {
 public:
  using CommandError::CommandError;
};

/// Whether a job that ended failed still yields its document: export writes what a failed
/// experiment did finish; a figure needs a whole result.
enum class FailedJobDocument { kRefuse, kAccept };

/// The result document that `source` names on foid's command line (plot, report, export):
/// the JSON of a file written by `foid run --json` when `source` is a file; otherwise the
/// document of foidd's job of that id, fetched whole (client/result_fetch.h). A name that
/// looks like a path (a '/' or a ".json" ending) but is no file is a missing file, not a job
/// id sent to foidd. Throws ResultSourceError.
nlohmann::json LoadResultDocument(const std::string& source, const ConnectionOptions& connection,
                                  FailedJobDocument failed = FailedJobDocument::kRefuse);

}  // namespace foid::client
