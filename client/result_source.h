#pragma once

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "client/service_connection.h"

namespace foid::client {

/// The result could not be had: no such file or job, not JSON, not finished, failed, or
/// foidd refused. Carries the error as "field: rule" and the exit code (client/exit_codes.h).
class ResultSourceError : public std::runtime_error {
 public:
  ResultSourceError(std::string field, std::string rule, int exit_code)
      : std::runtime_error(field + ": " + rule), field_(std::move(field)), rule_(std::move(rule)),
        exit_code_(exit_code) {}
  const std::string& field() const { return field_; }
  const std::string& rule() const { return rule_; }
  int exit_code() const { return exit_code_; }

 private:
  std::string field_, rule_;
  int exit_code_;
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
