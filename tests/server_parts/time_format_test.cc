#include "server/time_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ctime>
#include <random>

#include "core/invalid_argument.h"

namespace foid::server {
namespace {

// 2026-12-14T14:03:07Z is 1797256987 unix seconds (date -u -d 2026-12-14T14:03:07Z +%s).
constexpr double kReference = 1797256987.0;

TEST(TimeFormat, FormatsUtcWithMilliseconds) {
  EXPECT_EQ(FormatUtc(kReference + 0.125), "2026-12-14T14:03:07.125Z");
  EXPECT_EQ(FormatUtc(0.0), "1970-01-01T00:00:00.000Z");
  EXPECT_EQ(FormatUtc(951782400.9996), "2000-02-29T00:00:00.999Z");  // leap day; never rounds up
  EXPECT_EQ(FormatUtc(253402300799.0), "9999-12-31T23:59:59.000Z");
}

// The C library's calendar (gmtime_r and strftime) as the second method, on a spread of times
// from 1970 to 2200 with every month, leap years and the turn of each century in it.
TEST(TimeFormat, AgreesWithTheCLibrarysCalendar) {
  std::mt19937_64 random(7);
  std::uniform_int_distribution<long long> second(0, 7'258'118'400LL);  // to 2200-01-01
  for (int k = 0; k < 20000; ++k) {
    const long long at = second(random);
    const std::time_t seconds = static_cast<std::time_t>(at);
    std::tm utc{};
    ASSERT_NE(gmtime_r(&seconds, &utc), nullptr);
    char expected[32];
    std::strftime(expected, sizeof expected, "%Y-%m-%dT%H:%M:%S.250Z", &utc);
    ASSERT_EQ(FormatUtc(static_cast<double>(at) + 0.25), expected) << at;
  }
}

TEST(TimeFormat, ATimeNoCalendarDateFitsIsShownAsTheNumber) {
  EXPECT_EQ(FormatUtc(-1.5), "-1.5 s (unix time)");
  EXPECT_EQ(FormatUtc(1e300), "1.0000000000000001e+300 s (unix time)");
  EXPECT_EQ(FormatUtc(std::nan("")), "nan s (unix time)");
}

TEST(TimeFormat, ParsesWhatUsersType) {
  EXPECT_DOUBLE_EQ(ParseUtc("2026-12-14T14:03:07Z", "t"), kReference);
  EXPECT_DOUBLE_EQ(ParseUtc("2026-12-14T14:03:07.5", "t"), kReference + 0.5);
  EXPECT_DOUBLE_EQ(ParseUtc("2026-12-14 14:03", "t"), kReference - 7.0);
  EXPECT_DOUBLE_EQ(ParseUtc("2026-12-14", "t"), kReference - (14 * 3600 + 3 * 60 + 7));
  EXPECT_DOUBLE_EQ(ParseUtc("1797256987.25", "t"), kReference + 0.25);
  EXPECT_DOUBLE_EQ(ParseUtc(FormatUtc(kReference + 0.375), "t"), kReference + 0.375);
}

TEST(TimeFormat, RejectsAnythingElseNamingTheField) {
  for (const char* text : {"", "yesterday", "2026-13-01", "2026-12-14T25:00", "2026-12-14Tnoon",
                           "2026-12-14T14:03:07Zjunk", "nan"}) {
    try {
      ParseUtc(text, "created_after");
      ADD_FAILURE() << "accepted \"" << text << "\"";
    } catch (const InvalidArgument& error) {
      EXPECT_EQ(error.field(), "created_after");
    }
  }
}

}  // namespace
}  // namespace foid::server
