#include "client/error_printer.h"

#include <iostream>

#include "core/job/json_text.h"

namespace foid::client {
namespace {

// The error object's field and rule when both are strings (foidd always sends them; whatever
// else answers on the domain might not).
bool HasFieldAndRule(const nlohmann::json& document) {
  if (!document.is_object() || !document.contains("error")) return false;
  const nlohmann::json& error = document["error"];
  return error.is_object() && error.contains("field") && error["field"].is_string() &&
         error.contains("rule") && error["rule"].is_string();
}

}  // namespace

int PrintError(bool json_output, const CommandError& error) {
  if (json_output) {
    std::cout << DumpJson(ErrorDocument(error.field(), error.rule()), 2) << "\n";
  } else {
    std::cerr << "foid: error: " << error.field() << ": " << error.rule() << "\n";
  }
  return error.exit_code();
}

int PrintErrorDocument(bool json_output, const nlohmann::json& document,
                       const std::string& fallback_rule, int exit_code) {
  if (!HasFieldAndRule(document))
    return PrintError(json_output, {"(reply)", fallback_rule, exit_code});
  if (!json_output) {
    const nlohmann::json& error = document["error"];
    return PrintError(false, {error["field"].get<std::string>(), error["rule"].get<std::string>(),
                              exit_code});
  }
  std::cout << DumpJson(document, 2) << "\n";
  return exit_code;
}

}  // namespace foid::client
