#include "client/result_source.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "client/exit_codes.h"
#include "client/result_fetch.h"

namespace foid::client {
namespace {

using nlohmann::json;
using transport::ReplyStatus;

json ReadResultFile(const std::string& path) {
  std::ifstream file(path);
  if (!file.good()) throw ResultSourceError("RESULT", "cannot read " + path, kExitInvalidInput);
  std::stringstream text;
  text << file.rdbuf();
  json document = json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded())
    throw ResultSourceError("RESULT", path + " is not JSON (expected the output of `foid run --json`)",
                            kExitInvalidInput);
  return document;
}

bool LooksLikePath(const std::string& source) {
  return source.find('/') != std::string::npos || source.ends_with(".json");
}

}  // namespace

json LoadResultDocument(const std::string& source, const ConnectionOptions& connection,
                        FailedJobDocument failed) {
  if (std::filesystem::is_regular_file(source)) return ReadResultFile(source);
  if (LooksLikePath(source)) throw ResultSourceError("RESULT", "no such file: " + source, kExitInvalidInput);
  ServiceConnection service(connection);
  ServiceReply reply = FetchResult(service, source);
  if (reply.status == ReplyStatus::kOk ||
      (reply.status == ReplyStatus::kJobFailed && failed == FailedJobDocument::kAccept))
    return std::move(reply.body);
  const json& error = reply.body.contains("error") ? reply.body["error"] : json();
  if (reply.status == ReplyStatus::kNotFound)
    throw ResultSourceError("RESULT", "no file and no job named '" + source + "'", kExitNotFound);
  throw ResultSourceError(error.is_object() ? error.value("field", "JOB") : "JOB",
                          error.is_object() ? error.value("rule", "no result") : "no result",
                          ExitCodeOf(reply.status));
}

}  // namespace foid::client
