#include "server/time_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "core/invalid_argument.h"

namespace foid::server {

std::string FormatUtc(double unix_seconds) {
  const double whole = std::floor(unix_seconds);
  const std::time_t seconds = static_cast<std::time_t>(whole);
  const int milliseconds = std::min(999, static_cast<int>(std::lround((unix_seconds - whole) * 1000)));
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[96];  // room for every int the format could print (-Wformat-truncation)
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, milliseconds);
  return text;
}

double ParseUtc(const std::string& text, const std::string& field) {
  const std::string rule =
      "must be a UTC time such as 2026-12-14, 2026-12-14T14:03:07Z or unix seconds (got \"" +
      text + "\")";
  char* end = nullptr;
  const double plain = std::strtod(text.c_str(), &end);
  if (!text.empty() && end == text.c_str() + text.size() && text.find('-') == std::string::npos) {
    Require(std::isfinite(plain), field, rule);
    return plain;
  }
  std::tm utc{};
  int consumed = 0;
  int fields = std::sscanf(text.c_str(), "%4d-%2d-%2d%n", &utc.tm_year, &utc.tm_mon, &utc.tm_mday,
                           &consumed);
  Require(fields == 3, field, rule);
  std::size_t at = static_cast<std::size_t>(consumed);
  double fraction = 0.0;
  if (at < text.size() && (text[at] == 'T' || text[at] == ' ')) {
    int more = 0;
    fields = std::sscanf(text.c_str() + at + 1, "%2d:%2d%n", &utc.tm_hour, &utc.tm_min, &more);
    Require(fields == 2, field, rule);
    at += 1 + static_cast<std::size_t>(more);
    if (at < text.size() && text[at] == ':') {
      fields = std::sscanf(text.c_str() + at + 1, "%2d%n", &utc.tm_sec, &more);
      Require(fields == 1, field, rule);
      at += 1 + static_cast<std::size_t>(more);
      if (at < text.size() && text[at] == '.') {
        const char* begin = text.c_str() + at;
        fraction = std::strtod(begin, &end);
        at += static_cast<std::size_t>(end - begin);
      }
    }
  }
  if (at < text.size() && text[at] == 'Z') ++at;
  Require(at == text.size(), field, rule);
  Require(utc.tm_mon >= 1 && utc.tm_mon <= 12 && utc.tm_mday >= 1 && utc.tm_mday <= 31 &&
              utc.tm_hour <= 23 && utc.tm_min <= 59 && utc.tm_sec <= 60,
          field, rule);
  utc.tm_year -= 1900;
  utc.tm_mon -= 1;
  return static_cast<double>(timegm(&utc)) + fraction;
}

}  // namespace foid::server
