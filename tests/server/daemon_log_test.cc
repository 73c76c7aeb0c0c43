// foidd's logs (docs/service.md "Logs"): --log-format json writes one JSON object a line with
// the documented fields, and SIGHUP makes a --log-file renamed by logrotate start anew.

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/daemon_harness.h"
#include "tests/support/wait_until.h"

namespace foid::testing {
namespace {

using nlohmann::json;

std::string ReadFile(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

bool Contains(const std::string& path, const std::string& text) {
  return ReadFile(path).find(text) != std::string::npos;
}

TEST(DaemonLogTest, JsonLinesCarryTheDocumentedFields) {
  DaemonProcess daemon;
  daemon.Start({"--log-format", "json"});
  // The start and stop lines, which every daemon writes (and "stopping" between them).
  ASSERT_EQ(daemon.Stop(), 0);
  const std::vector<std::string> lines = Lines(daemon.Log());
  ASSERT_GE(lines.size(), 3u) << daemon.Log();  // serving, stopping, stopped
  const std::regex rfc3339_ms(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)");
  const std::regex snake_case("[a-z][a-z0-9_]*");
  std::vector<std::string> events;
  for (const std::string& line : lines) {
    const json record = json::parse(line, nullptr, /*allow_exceptions=*/false);
    ASSERT_TRUE(record.is_object()) << "not a JSON object: " << line;
    ASSERT_TRUE(record["time"].is_string()) << line;
    EXPECT_TRUE(std::regex_match(record["time"].get<std::string>(), rfc3339_ms)) << line;
    EXPECT_TRUE(record["level"] == "info" || record["level"] == "warning" ||
                record["level"] == "error")
        << line;
    EXPECT_EQ(record["program"], "foidd") << line;
    ASSERT_TRUE(record["event"].is_string()) << line;
    EXPECT_TRUE(std::regex_match(record["event"].get<std::string>(), snake_case)) << line;
    EXPECT_TRUE(record["message"].is_string()) << line;
    EXPECT_TRUE(record["fields"].is_object()) << line;
    ASSERT_TRUE(record["daemon"].is_string()) << line;
    EXPECT_FALSE(record["daemon"].get<std::string>().empty()) << line;
    events.push_back(record["event"].get<std::string>());
  }
  EXPECT_EQ(events.front(), "serving");
  EXPECT_EQ(events.back(), "stopped");
  const json serving = json::parse(lines.front());
  EXPECT_EQ(serving["fields"]["database"], daemon.database());
  EXPECT_EQ(serving["fields"]["workers"], 2);
  EXPECT_EQ(serving["fields"]["domain"], daemon.domain());
}

TEST(DaemonLogTest, SighupStartsANewFileAtTheLogPath) {
  DaemonProcess daemon;
  const std::string path = (daemon.folder() / "foidd-file.log").string();
  const std::string rotated = path + ".1";
  daemon.Start({"--log-file", path});
  ASSERT_TRUE(Contains(path, "foidd: serving ")) << ReadFile(path);
  std::filesystem::rename(path, rotated);  // what logrotate does before its postrotate
  ASSERT_EQ(kill(daemon.pid(), SIGHUP), 0);
  ASSERT_TRUE(test_support::WaitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(20),
                                      [&] { return Contains(path, "reopened the log file"); }))
      << "no new file at " << path << "; the rotated one holds:\n" << ReadFile(rotated);
  ASSERT_EQ(daemon.Stop(), 0);  // SIGHUP did not stop it
  EXPECT_TRUE(Contains(path, "foidd: stopped"));
  EXPECT_FALSE(Contains(rotated, "foidd: stopped"));
  EXPECT_TRUE(Contains(rotated, "foidd: serving "));
}

}  // namespace
}  // namespace foid::testing
