#include "server/time_format.h"

#include <gtest/gtest.h>

#include "core/invalid_argument.h"

namespace foid::server {
namespace {

// 2026-12-14T14:03:07Z is 1797256987 unix seconds (date -u -d 2026-12-14T14:03:07Z +%s).
constexpr double kReference = 1797256987.0;

TEST(TimeFormat, FormatsUtcWithMilliseconds) {
  EXPECT_EQ(FormatUtc(kReference + 0.125), "2026-12-14T14:03:07.125Z");
  EXPECT_EQ(FormatUtc(0.0), "1970-01-01T00:00:00.000Z");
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
