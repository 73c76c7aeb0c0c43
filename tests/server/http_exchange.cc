#include "tests/server/http_exchange.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <regex>
#include <stdexcept>

namespace foid::testing {

HttpAnswer ExchangeHttp(int port, const std::string& request) {
  const int sock = socket(AF_INET, SOCK_STREAM, 0);
  if (sock < 0) throw std::runtime_error("socket failed");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(sock, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(sock);
    throw std::runtime_error("cannot connect to 127.0.0.1:" + std::to_string(port));
  }
  for (std::size_t sent = 0; sent < request.size();) {
    const ssize_t count = send(sock, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (count <= 0) break;  // the server refused early and closed
    sent += static_cast<std::size_t>(count);
  }
  std::string raw;
  char buffer[65536];
  pollfd entry{sock, POLLIN, 0};
  // A guard against a hang only: foidd closes every connection after its one answer.
  while (poll(&entry, 1, 60000) > 0) {
    const ssize_t count = recv(sock, buffer, sizeof buffer, 0);
    if (count <= 0) break;
    raw.append(buffer, static_cast<std::size_t>(count));
  }
  close(sock);
  HttpAnswer answer;
  const std::size_t head_end = raw.find("\r\n\r\n");
  std::smatch status;
  const std::string head = raw.substr(0, head_end);
  if (!std::regex_search(head, status, std::regex(R"(^HTTP/1\.[01] (\d{3}))"))) return answer;
  answer.status = std::stoi(status[1].str());
  std::size_t line = head.find("\r\n");
  while (line != std::string::npos) {
    const std::size_t next = head.find("\r\n", line + 2);
    const std::string header = head.substr(line + 2, next == std::string::npos ? std::string::npos : next - line - 2);
    const std::size_t colon = header.find(':');
    if (colon != std::string::npos) {
      std::string name = header.substr(0, colon);
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      const std::size_t value = header.find_first_not_of(' ', colon + 1);
      answer.headers[name] = value == std::string::npos ? "" : header.substr(value);
    }
    line = next;
  }
  if (head_end != std::string::npos) answer.body = raw.substr(head_end + 4);
  return answer;
}

HttpAnswer GetHttp(int port, const std::string& target, const std::string& authorization) {
  std::string request = "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  if (!authorization.empty()) request += "Authorization: " + authorization + "\r\n";
  return ExchangeHttp(port, request + "Connection: close\r\n\r\n");
}

int HttpPortInLog(const std::string& log) {
  std::smatch found;
  if (!std::regex_search(log, found, std::regex(R"(HTTP .* on http://127\.0\.0\.1:(\d+)/)"))) return -1;
  return std::stoi(found[1].str());
}

}  // namespace foid::testing
