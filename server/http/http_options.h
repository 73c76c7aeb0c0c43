#pragma once

#include <string>

namespace foid::server {

/// foidd --http, --http-token and --http-token-file (docs/service.md "Metrics and dashboard").
struct HttpOptions {
  /// "HOST:PORT" ("[::1]:PORT" for IPv6); empty: no HTTP server (the default). Port 0 takes a
  /// free port, which foidd prints.
  std::string listen;
  /// Non-empty: every request must carry it (Authorization: Bearer TOKEN, or Basic with it as
  /// the password). Required for a HOST that is not a loopback address.
  std::string token;
};

struct ListenAddress {
  std::string host;  ///< a numeric IPv4 or IPv6 address, without brackets
  int port = 0;
};

/// Parses --http: a numeric IPv4 address, or an IPv6 one in brackets, or "localhost"
/// (127.0.0.1), then ":PORT" with PORT 0-65535. Throws InvalidArgument on "--http" naming the
/// rule; host names other than localhost are refused (which address they bind is DNS's choice).
ListenAddress ParseListenAddress(const std::string& text);

/// 127.0.0.0/8 and ::1.
bool IsLoopbackAddress(const std::string& host);

/// Throws InvalidArgument on "--http-token" unless the token is 16-256 characters of RFC 6750's
/// b64token (A-Z a-z 0-9 - . _ ~ + / and trailing =).
void CheckHttpToken(const std::string& token);

/// The token in `path`: its first line, without the line end. Throws InvalidArgument on
/// "--http-token-file" if the file cannot be read.
std::string ReadHttpTokenFile(const std::string& path);

/// Parses and checks the options together: the address, the token if given, and that a
/// non-loopback address has a token. Throws InvalidArgument.
ListenAddress CheckHttpOptions(const HttpOptions& options);

}  // namespace foid::server
