#pragma once

// The tests' HTTP client: raw bytes over a TCP socket, so that they can send what no HTTP
// library would (a malformed request line, an endless header), and read foidd's answer as sent.

#include <map>
#include <string>

namespace foid::testing {

struct HttpAnswer {
  int status = -1;  ///< -1: no status line came back (the connection was closed or reset)
  std::map<std::string, std::string> headers;  ///< names in lower case
  std::string body;
};

/// Sends `request` as it is to 127.0.0.1:`port` and reads until the server closes (foidd
/// serves one request per connection). A send the server cut short is not an error: the
/// answer read so far is returned.
HttpAnswer ExchangeHttp(int port, const std::string& request);

/// GET `target` with an optional Authorization header value.
HttpAnswer GetHttp(int port, const std::string& target, const std::string& authorization = "");

/// The port of "foidd: HTTP ... on http://127.0.0.1:PORT/" in a foidd log; -1 if absent.
int HttpPortInLog(const std::string& log);

}  // namespace foid::testing
