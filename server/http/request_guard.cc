#include "server/http/request_guard.h"

#include <array>
#include <cctype>

namespace foid::server {
namespace {

bool StartsWithCaseless(std::string_view text, std::string_view prefix) {
  if (text.size() < prefix.size()) return false;
  for (std::size_t k = 0; k < prefix.size(); ++k)
    if (std::tolower(static_cast<unsigned char>(text[k])) != std::tolower(static_cast<unsigned char>(prefix[k])))
      return false;
  return true;
}

// RFC 4648 base64; nullopt for any other character or a bad length.
std::optional<std::string> DecodeBase64(std::string_view text) {
  constexpr std::string_view kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  if (text.size() % 4 != 0) return std::nullopt;
  std::string out;
  unsigned value = 0;
  int bits = 0;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (c == '=') {
      if (k + 2 < text.size() || (k + 1 < text.size() && text[k + 1] != '=')) return std::nullopt;
      break;
    }
    const std::size_t digit = kAlphabet.find(c);
    if (digit == std::string_view::npos) return std::nullopt;
    value = (value << 6) | static_cast<unsigned>(digit);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((value >> bits) & 0xFF);
    }
  }
  return out;
}

std::string_view TrimSpaces(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

}  // namespace

HeadState ClassifyRequestHead(std::string_view received) {
  const std::size_t line_end = received.find("\r\n");
  if ((line_end == std::string_view::npos && received.size() > kMaxHttpRequestLineBytes) ||
      (line_end != std::string_view::npos && line_end > kMaxHttpRequestLineBytes))
    return HeadState::kRequestLineTooLong;
  const std::size_t end = received.find("\r\n\r\n");
  if (end != std::string_view::npos && end + 4 <= kMaxHttpHeadBytes) return HeadState::kComplete;
  if (received.size() >= kMaxHttpHeadBytes) return HeadState::kHeadTooLarge;
  return HeadState::kIncomplete;
}

bool ConstantTimeEqual(std::string_view a, std::string_view b) {
  // Every byte of the longer one is looked at; only the lengths show in the time taken.
  const std::size_t length = std::max(a.size(), b.size());
  unsigned char difference = a.size() == b.size() ? 0 : 1;
  for (std::size_t k = 0; k < length; ++k) {
    const unsigned char x = k < a.size() ? static_cast<unsigned char>(a[k]) : 0;
    const unsigned char y = k < b.size() ? static_cast<unsigned char>(b[k]) : 0;
    difference |= static_cast<unsigned char>(x ^ y);
  }
  return difference == 0;
}

bool AuthorizationCarries(std::string_view authorization, const std::string& token) {
  authorization = TrimSpaces(authorization);
  if (StartsWithCaseless(authorization, "Bearer "))
    return ConstantTimeEqual(TrimSpaces(authorization.substr(7)), token);
  if (StartsWithCaseless(authorization, "Basic ")) {
    const std::optional<std::string> credentials = DecodeBase64(TrimSpaces(authorization.substr(6)));
    if (!credentials) return false;
    const std::size_t colon = credentials->find(':');
    return colon != std::string::npos &&
           ConstantTimeEqual(std::string_view(*credentials).substr(colon + 1), token);
  }
  return false;
}

std::optional<HttpRefusal> RefuseHttpRequest(const HttpRequestFacts& request,
                                             const std::string& token) {
  if (!token.empty() && !(request.authorization && AuthorizationCarries(*request.authorization, token)))
    return HttpRefusal{401, "this foidd needs its token: Authorization: Bearer TOKEN"};
  if (request.method != "GET" && request.method != "HEAD")
    return HttpRefusal{405, "only GET and HEAD: nothing over HTTP changes a job"};
  if (request.has_body) return HttpRefusal{413, "a request to foidd carries no body"};
  return std::nullopt;
}

}  // namespace foid::server
