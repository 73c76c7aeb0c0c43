// server/log/logger: the two line formats (docs/service.md "Logs").

#include "server/log/logger.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace foid::server {
namespace {

using nlohmann::json;

// 2026-12-24T22:31:07.125Z: 1798151467 s after the epoch (date -u -d @1798151467), and 125 ms.
constexpr long long kUnixMs = 1798151467125;

TEST(LoggerTest, TextIsTheProgramAndTheMessage) {
  const LogRecord record{LogLevel::kWarning, "admission_queue_full", "the queue is full", "",
                         {{"submits", 256}}};
  EXPECT_EQ(FormatLogLine(LogFormat::kText, "foidd", "lab-1", kUnixMs, record),
            "foidd: the queue is full");
}

TEST(LoggerTest, JsonHoldsEveryFieldAndTheJobWhenGiven) {
  const LogRecord record{LogLevel::kInfo, "part_taken_back", "job j1: part 2 runs here", "j1",
                         {{"part", 2}}};
  const json line = json::parse(FormatLogLine(LogFormat::kJson, "foidd", "lab-1", kUnixMs, record));
  EXPECT_EQ(line, (json{{"time", "2026-12-24T22:31:07.125Z"},
                        {"level", "info"},
                        {"program", "foidd"},
                        {"daemon", "lab-1"},
                        {"job", "j1"},
                        {"event", "part_taken_back"},
                        {"message", "job j1: part 2 runs here"},
                        {"fields", {{"part", 2}}}}));
}

TEST(LoggerTest, JsonWithoutAJobHasNoJobAndAlwaysAnObjectOfFields) {
  const LogRecord record{LogLevel::kError, "fatal", "fatal: boom", "", nullptr};
  const json line = json::parse(FormatLogLine(LogFormat::kJson, "foid-worker", "", kUnixMs, record));
  EXPECT_FALSE(line.contains("job"));
  EXPECT_EQ(line["fields"], json::object());
  EXPECT_EQ(line["level"], "error");
  EXPECT_EQ(line["daemon"], "");
}

TEST(LoggerTest, IllFormedUtf8IsReplacedNotThrown) {
  const LogRecord record{LogLevel::kWarning, "reply_send_failed", "bad \xff byte", "", {}};
  const std::string text = FormatLogLine(LogFormat::kJson, "foidd", "d", kUnixMs, record);
  EXPECT_EQ(json::parse(text)["message"], "bad \xEF\xBF\xBD byte");  // U+FFFD
}

TEST(LoggerTest, ParseLogFormatNamesTheRule) {
  EXPECT_EQ(ParseLogFormat("json"), LogFormat::kJson);
  EXPECT_EQ(ParseLogFormat("text"), LogFormat::kText);
  try {
    ParseLogFormat("yaml");
    FAIL() << "yaml accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("must be text or json"), std::string::npos);
  }
}

}  // namespace
}  // namespace foid::server
