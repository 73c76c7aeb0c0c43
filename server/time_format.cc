#include "server/time_format.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "core/invalid_argument.h"

namespace foid::server {

namespace {

// Writes `value` as exactly `width` decimal digits (zero-padded) at `out`.
char* WriteDigits(char* out, int value, int width) {
  for (int k = width - 1; k >= 0; --k, value /= 10) out[k] = static_cast<char>('0' + value % 10);
  return out + width;
}

}  // namespace

std::string FormatUtc(double unix_seconds) {
  // Civil calendar arithmetic (std::chrono) and digits written by hand: every status, list row
  // and health reply formats its times, and gmtime_r + snprintf cost ~8 000 instructions a
  // time, a tenth of a whole `status` request once its query is a prepared statement.
  using namespace std::chrono;
  // 1970-01-01 to 9999-12-31: every time the clock or the store holds. Anything else (a
  // corrupt row) is shown as the number it is rather than as a wrong date.
  constexpr double kYear10000 = 253402300800.0;
  if (!(unix_seconds >= 0.0 && unix_seconds < kYear10000)) {
    char number[64];
    std::snprintf(number, sizeof number, "%.17g s (unix time)", unix_seconds);
    return number;
  }
  const double whole = std::floor(unix_seconds);
  const int milliseconds =
      std::min(999, static_cast<int>(std::lround((unix_seconds - whole) * 1000)));
  const sys_seconds at{seconds(static_cast<long long>(whole))};
  const sys_days day = floor<days>(at);
  const year_month_day date{day};
  const hh_mm_ss<seconds> time{at - day};
  const int year = static_cast<int>(date.year());
  char text[24];  // "YYYY-MM-DDTHH:MM:SS.mmmZ"
  char* out = WriteDigits(text, year, 4);
  *out++ = '-';
  out = WriteDigits(out, static_cast<int>(static_cast<unsigned>(date.month())), 2);
  *out++ = '-';
  out = WriteDigits(out, static_cast<int>(static_cast<unsigned>(date.day())), 2);
  *out++ = 'T';
  out = WriteDigits(out, static_cast<int>(time.hours().count()), 2);
  *out++ = ':';
  out = WriteDigits(out, static_cast<int>(time.minutes().count()), 2);
  *out++ = ':';
  out = WriteDigits(out, static_cast<int>(time.seconds().count()), 2);
  *out++ = '.';
  out = WriteDigits(out, milliseconds, 3);
  *out++ = 'Z';
  return std::string(text, out);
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
