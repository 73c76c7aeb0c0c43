#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "client/command_error.h"

// The one printer of foid's errors (docs/client.md "Exit codes and errors"): with --json the
// document {"error": {"field", "rule"}} on stdout, else "foid: error: FIELD: RULE" on stderr.
namespace foid::client {

/// Prints `error` and returns its exit code.
int PrintError(bool json_output, const CommandError& error);

/// Prints an error document that foidd sent ({"error": {"field", "rule"}, …}) and returns
/// `exit_code`. With --json the document goes out as it came (a not-finished job's reply
/// carries its status beside the error); one without a field and a rule is printed as the
/// field "(reply)" with `fallback_rule`, as the Python module names it.
int PrintErrorDocument(bool json_output, const nlohmann::json& document,
                       const std::string& fallback_rule, int exit_code);

}  // namespace foid::client
