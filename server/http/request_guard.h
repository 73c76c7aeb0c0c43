#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace foid::server {

/// The bounds on one HTTP request (docs/service.md "Metrics and dashboard"). The request line
/// bound is cpp-httplib's own URI limit, so that both refuse the same requests with 414.
inline constexpr std::size_t kMaxHttpRequestLineBytes = 8192;
inline constexpr std::size_t kMaxHttpHeadBytes = 16384;  ///< request line and headers

/// How far a request's head (request line and headers, up to the empty line) has come.
enum class HeadState { kIncomplete, kComplete, kRequestLineTooLong, kHeadTooLarge };

/// Classifies the bytes received so far on a connection: complete once "\r\n\r\n" is within
/// kMaxHttpHeadBytes; too long once the first line or the head passes its bound without
/// ending. Lets the server refuse an endless head after reading at most the bound.
HeadState ClassifyRequestHead(std::string_view received);

/// A refused request: its HTTP status and a one-line reason for the body.
struct HttpRefusal {
  int status = 400;
  std::string reason;
};

/// What the guard looks at, after the head is parsed.
struct HttpRequestFacts {
  std::string_view method;
  std::optional<std::string_view> authorization;  ///< the Authorization header, if any
  bool has_body = false;  ///< a Content-Length other than 0, or a Transfer-Encoding
};

/// The refusal for a request that is not a plain read, else nullopt. With a token, first a
/// missing or wrong Authorization (401); then any method but GET and HEAD (405: nothing over
/// HTTP changes a job); then a body (413: no request needs one).
std::optional<HttpRefusal> RefuseHttpRequest(const HttpRequestFacts& request,
                                             const std::string& token);

/// True when `authorization` is "Bearer TOKEN", or "Basic" with base64 "USER:TOKEN" for any
/// user (what a browser sends after its password prompt). Compares in time that depends on
/// the lengths only, not on where the first difference is.
bool AuthorizationCarries(std::string_view authorization, const std::string& token);

/// Equality in time independent of the position of the first differing byte.
bool ConstantTimeEqual(std::string_view a, std::string_view b);

}  // namespace foid::server
