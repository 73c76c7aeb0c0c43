#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace foid {

/// The deepest nesting of arrays and objects any foid document needs is 6 (a Hessian row in
/// design.application); 64 leaves room for any future field and stops hostile input long
/// before the stack does.
inline constexpr int kMaximumJsonDepth = 64;
/// The largest request body foidd accepts (proto's kMaxBodyBytes is the same 16 MiB).
inline constexpr std::size_t kMaximumJsonBytes = std::size_t{16} << 20;

/// What ParseJsonText accepts. Size is checked before a byte is parsed, depth while parsing
/// (before the containers below that depth are built).
struct JsonTextLimits {
  std::size_t max_bytes = kMaximumJsonBytes;
  int max_depth = kMaximumJsonDepth;
};

/// Parses JSON text from an untrusted source (a request body, a spec file) into a document.
///
/// Throws InvalidArgument, and nothing else but std::bad_alloc:
///  - `document` (e.g. "body", "(document)") with "must be at most … bytes" for oversized
///    text, "must be JSON: …" for a syntax error (including ill-formed UTF-8 in a string),
///    "must nest at most 64 arrays and objects" for deep nesting;
///  - the path of the value ("design.power_bound", "data.u[3]") for a number that does not
///    fit a double (1e400): JSON has no such number, and foid would read it as infinity.
/// Messages quote the input only after replacing bytes that are not printable ASCII with
/// \xNN, so an error about bad bytes is itself valid UTF-8.
nlohmann::json ParseJsonText(std::string_view text, const std::string& document,
                             const JsonTextLimits& limits = {});

/// The one shape of an error everywhere in foid: {"field": field, "rule": rule}.
nlohmann::json ErrorObject(const std::string& field, const std::string& rule);
/// {"error": ErrorObject(field, rule)}: a reply body, a worker result, a client's --json.
nlohmann::json ErrorDocument(const std::string& field, const std::string& rule);

/// json::dump that cannot throw on strings holding ill-formed UTF-8 (a method name, a file
/// name or a message quoting raw input): such bytes become U+FFFD.
std::string DumpJson(const nlohmann::json& value, int indent = -1);

}  // namespace foid
