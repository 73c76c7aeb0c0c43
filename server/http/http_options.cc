#include "server/http/http_options.h"

#include <arpa/inet.h>

#include <cctype>
#include <charconv>
#include <fstream>

#include "core/invalid_argument.h"

namespace foid::server {

ListenAddress ParseListenAddress(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  Require(colon != std::string::npos && colon + 1 < text.size(), "--http",
          "must be HOST:PORT, e.g. 127.0.0.1:9464 (got \"" + text + "\")");
  std::string host = text.substr(0, colon);
  const std::string port_text = text.substr(colon + 1);
  int port = -1;
  const auto [end, error] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  Require(error == std::errc() && end == port_text.data() + port_text.size() && port >= 0 &&
              port <= 65535,
          "--http", "the port must be 0-65535 (got \"" + port_text + "\")");
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
    in6_addr address{};
    Require(inet_pton(AF_INET6, host.c_str(), &address) == 1, "--http",
            "the host in brackets must be an IPv6 address (got \"" + host + "\")");
    return {host, port};
  }
  if (host == "localhost") host = "127.0.0.1";
  in_addr address{};
  Require(inet_pton(AF_INET, host.c_str(), &address) == 1, "--http",
          "the host must be a numeric IPv4 address, [IPv6] or localhost (got \"" + host + "\")");
  return {host, port};
}

bool IsLoopbackAddress(const std::string& host) {
  in_addr v4{};
  if (inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  if (inet_pton(AF_INET6, host.c_str(), &v6) == 1) {
    static const in6_addr loopback = IN6ADDR_LOOPBACK_INIT;
    return std::equal(std::begin(v6.s6_addr), std::end(v6.s6_addr), std::begin(loopback.s6_addr));
  }
  return false;
}

void CheckHttpToken(const std::string& token) {
  Require(token.size() >= 16 && token.size() <= 256, "--http-token",
          "must be 16-256 characters (got " + std::to_string(token.size()) + ")");
  const std::size_t padding = token.find_last_not_of('=') + 1;
  for (std::size_t k = 0; k < padding; ++k) {
    const unsigned char c = static_cast<unsigned char>(token[k]);
    Require(std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '+' || c == '/',
            "--http-token",
            "may hold only A-Z a-z 0-9 - . _ ~ + / and trailing = (RFC 6750 b64token)");
  }
}

std::string ReadHttpTokenFile(const std::string& path) {
  std::ifstream in(path);
  std::string token;
  Require(in.is_open() && static_cast<bool>(std::getline(in, token)), "--http-token-file",
          "cannot read a token from '" + path + "'");
  if (!token.empty() && token.back() == '\r') token.pop_back();
  return token;
}

ListenAddress CheckHttpOptions(const HttpOptions& options) {
  const ListenAddress address = ParseListenAddress(options.listen);
  if (!options.token.empty()) CheckHttpToken(options.token);
  Require(!options.token.empty() || IsLoopbackAddress(address.host), "--http",
          "an address that is not loopback (" + address.host +
              ") needs --http-token or --http-token-file: the dashboard shows every job");
  return address;
}

}  // namespace foid::server
