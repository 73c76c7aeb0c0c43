#include "core/job/json_text.h"

#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"

namespace foid {
namespace {

using nlohmann::json;

// The error ParseJsonText raises for `text`, or nullopt if it parses.
std::optional<InvalidArgument> ParseError(std::string_view text, const JsonTextLimits& limits = {}) {
  try {
    ParseJsonText(text, "body", limits);
  } catch (const InvalidArgument& error) {
    return error;
  }
  return std::nullopt;
}

std::string Nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST(ParseJsonText, BuildsTheSameDocumentAsJsonParse) {
  const std::string text =
      R"({"kind": "design", "a": [1, -2, 3.5, true, null, "x"], "o": {"k": {"deep": [[1], []]}},)"
      R"( "big": 18446744073709551615, "neg": -9223372036854775808, "u": "\u00e9\u2200"})";
  EXPECT_EQ(ParseJsonText(text, "body"), json::parse(text));
  EXPECT_EQ(ParseJsonText("7", "body"), json(7));
  EXPECT_EQ(ParseJsonText(R"({"a": 1, "a": 2})", "body"), json::parse(R"({"a": 1, "a": 2})"));
}

TEST(ParseJsonText, TheDepthBoundIsExact) {
  EXPECT_EQ(ParseJsonText(Nested(kMaximumJsonDepth), "body"), json::parse(Nested(kMaximumJsonDepth)));
  const auto error = ParseError(Nested(kMaximumJsonDepth + 1));
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->field(), "body");
  EXPECT_NE(error->rule().find("at most 64"), std::string::npos) << error->rule();
}

TEST(ParseJsonText, DeepNestingOfSixHundredKilobytesIsRejectedWithoutRecursion) {
  // A body on which a recursive parser exhausts the stack: hence the nesting bound, checked
  // while parsing (docs/design.md §2, "Request front").
  const auto error = ParseError(std::string(600'000, '[') + std::string(600'000, ']'));
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->field(), "body");
  const auto objects = ParseError(R"({"a":)" + std::string(300'000, '{'));
  ASSERT_TRUE(objects.has_value());
  EXPECT_EQ(objects->field(), "body");
}

TEST(ParseJsonText, SizeIsCheckedBeforeParsing) {
  const auto error = ParseError("[1, 2, 3]", {.max_bytes = 8});
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->field(), "body");
  EXPECT_EQ(error->rule(), "must be at most 8 bytes (got 9)");
}

TEST(ParseJsonText, ANumberOutOfRangeNamesItsField) {
  auto error = ParseError(R"({"design": {"power_bound": 1e400}})");
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->field(), "design.power_bound");
  EXPECT_NE(error->rule().find("1e400"), std::string::npos) << error->rule();
  error = ParseError(R"({"data": {"u": [1, 2, -1e999]}})");
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->field(), "data.u[2]");
  error = ParseError(R"([[0], [1, 2e308]])");
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->field(), "[1][1]");
  error = ParseError("1e400");
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->field(), "body");
}

TEST(ParseJsonText, IllFormedUtf8IsASyntaxErrorWhoseMessageIsValidUtf8) {
  for (const std::string& text : {std::string("{\"kind\": \"\xff\xfe\"}"),
                                 std::string("{\"\xc3\x28\": 1}"), std::string("[\"\xed\xa0\x80\"]"),
                                 std::string("\xff")}) {
    const auto error = ParseError(text);
    ASSERT_TRUE(error.has_value()) << text;
    EXPECT_EQ(error->field(), "body");
    // dump() throws on ill-formed UTF-8 unless told otherwise: the rule must not need that.
    EXPECT_NO_THROW((void)ErrorDocument(error->field(), error->rule()).dump()) << error->rule();
  }
}

TEST(ParseJsonText, SyntaxErrorsAreInvalidInputNotExceptionsOfTheLibrary) {
  for (const std::string text : {"", "{", "[1,]", "{\"a\": NaN}", "{\"a\": Infinity}", "[1] x",
                                 "{\"a\" 1}", "'single'", "[01]"}) {
    const auto error = ParseError(text);
    ASSERT_TRUE(error.has_value()) << text;
    EXPECT_EQ(error->field(), "body") << text;
    EXPECT_EQ(error->rule().rfind("must be JSON", 0), 0u) << error->rule();
  }
}

TEST(ParseJsonText, AMessageQuotesAtMostAFewHundredBytesOfInput) {
  const auto error = ParseError("\"" + std::string(1'000'000, 'x'));  // unterminated string
  ASSERT_TRUE(error.has_value());
  EXPECT_LT(error->rule().size(), 1000u);
}

TEST(DumpJson, ReplacesIllFormedUtf8InsteadOfThrowing) {
  const json error = ErrorDocument("method", "got \"\xff\"");
  EXPECT_THROW((void)error.dump(), json::type_error);
  EXPECT_EQ(DumpJson(error), "{\"error\":{\"field\":\"method\",\"rule\":\"got \\\"\xef\xbf\xbd\\\"\"}}");
  EXPECT_EQ(DumpJson(ErrorObject("f", "r"), 2), "{\n  \"field\": \"f\",\n  \"rule\": \"r\"\n}");
}

}  // namespace
}  // namespace foid
