// The hostile-input corpus (tests/hostile/cases.json): every malformed spec and CSV file is
// refused by the real `foid run` and `foid submit` (exit 2, the field and the rule), every spec
// and request body written straight onto the DDS request topic is refused by a real foidd
// (status 2, the field), and foidd answers `health` after each one and stores nothing.

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"

namespace foid::testing {
namespace {

using nlohmann::json;

constexpr int kExitInvalidInput = 2;
constexpr int kInvalidRequest = 2;
constexpr int kOk = 0;

std::string Corpus(const std::string& relative) { return std::string(FOID_HOSTILE) + "/" + relative; }

std::string ReadBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot read " + path);
  std::stringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

const json& Cases() {
  static const json cases = json::parse(ReadBytes(Corpus("cases.json")));
  return cases;
}

std::string Numbers(std::size_t count, const char* item) {
  std::string text;
  text.reserve(count * 4);
  for (std::size_t i = 0; i < count; ++i) text += (i == 0 ? "" : ",") + std::string(item);
  return text;
}

// Bodies too large to commit, or not writable as JSON text in cases.json.
std::string GeneratedBody(const std::string& name) {
  if (name == "brackets_600k") return std::string(300'000, '[') + std::string(300'000, ']');
  if (name == "objects_300k") {
    std::string text;
    for (int i = 0; i < 100'000; ++i) text += "{\"a\":";
    return text + "1" + std::string(100'000, '}');
  }
  if (name == "sixteen_mib_plus_one") return std::string((16u << 20) + 1, ' ');
  if (name == "huge_array_lengths_differ") {  // 1.5·10^6 samples of u, one fewer of y: 6 MB
    json spec = json::parse(ReadBytes(Corpus("specs/identify_with_csv.json")));
    const std::string head = spec.dump();
    return head.substr(0, head.size() - 1) + R"(,"data":{"u":[)" + Numbers(1'500'000, "0.5") +
           R"(],"y":[)" + Numbers(1'499'999, "0.5") + "]}}";
  }
  if (name == "huge_array_of_strings") return R"({"kind":[)" + Numbers(1'000'000, "\"x\"") + "]}";
  if (name == "invalid_utf8_method") return "{}";
  throw std::runtime_error("no generator for " + name);
}

// A case's expectation, for failure messages.
std::string Describe(const json& item) { return item.dump(); }

void ExpectError(const json& error, const json& item, const std::string& field) {
  ASSERT_TRUE(error.is_object()) << Describe(item);
  EXPECT_EQ(error["field"], field) << Describe(item) << "\n got " << error.dump();
  const std::string rule = error.value("rule", "");
  EXPECT_FALSE(rule.empty()) << Describe(item);
  EXPECT_NE(rule.find(item["rule"].get<std::string>()), std::string::npos)
      << Describe(item) << "\n got " << error.dump();
}

class HostileInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    daemon_ = new DaemonProcess();
    daemon_->Start();
  }
  static void TearDownTestSuite() {
    delete daemon_;
    daemon_ = nullptr;
  }

  // foidd refuses `body` with status 2 on `field`, and still answers health.
  static void ExpectRefusedByDaemon(const std::string& method, const std::string& body,
                                    const json& item, const std::string& field) {
    const DaemonProcess::Reply reply = daemon_->Call(method, body, std::chrono::seconds(60));
    EXPECT_EQ(reply.status, kInvalidRequest) << Describe(item) << "\n" << daemon_->Log();
    ExpectError(reply.body["error"], item, field);
    EXPECT_EQ(reply.error.rfind(field + ": ", 0), 0u) << reply.error;
    ASSERT_EQ(daemon_->Call("health", "{}").status, kOk) << Describe(item) << "\n" << daemon_->Log();
  }

  static DaemonProcess* daemon_;
};

DaemonProcess* HostileInput::daemon_ = nullptr;

TEST_F(HostileInput, TheCorpusHoldsAtLeastFiftyCases) {
  EXPECT_GE(Cases()["specs"].size() + Cases()["csv"].size() + Cases()["bodies"].size(), 50u);
}

// `foid ARGUMENTS… --json` exits 2 and prints the error `item` expects.
void ExpectRefusedByClient(const ProgramRun& run, const json& item) {
  EXPECT_EQ(run.exit_code, kExitInvalidInput) << Describe(item) << "\n" << run.out;
  const json out = json::parse(run.out, nullptr, false);
  ASSERT_FALSE(out.is_discarded()) << Describe(item) << "\n" << run.out;
  ExpectError(out["error"], item, item["field"]);
}

TEST_F(HostileInput, FoidRunRefusesEveryMalformedSpec) {
  for (const json& item : Cases()["specs"])
    ExpectRefusedByClient(RunProgram({FOID_CLI, "run", Corpus(item["file"]), "--json"}), item);
}

TEST_F(HostileInput, FoidSubmitRefusesEveryMalformedSpecBeforeSendingIt) {
  for (const json& item : Cases()["specs"]) {
    ExpectRefusedByClient(
        RunClient({"submit", Corpus(item["file"]), "--json"}, daemon_->domain()), item);
  }
  EXPECT_EQ(daemon_->Call("list", "{}").body["total"], 0);
}

TEST_F(HostileInput, FoidRunRefusesEveryMalformedCsvFile) {
  const std::string spec = Corpus("specs/identify_with_csv.json");
  for (const json& item : Cases()["csv"]) {
    ExpectRefusedByClient(
        RunProgram({FOID_CLI, "run", spec, "--data", Corpus(item["file"]), "--json"}), item);
  }
}

TEST_F(HostileInput, FoiddRefusesEveryMalformedSpecSentStraightOverDds) {
  for (const json& item : Cases()["specs"]) {
    ExpectRefusedByDaemon("submit", ReadBytes(Corpus(item["file"])), item,
                          item.value("daemon_field", item["field"].get<std::string>()));
  }
  EXPECT_EQ(daemon_->Call("list", "{}").body["total"], 0);
}

TEST_F(HostileInput, FoiddRefusesEveryMalformedRequestBodyAndKeepsServing) {
  for (const json& item : Cases()["bodies"]) {
    const bool generated = item.contains("generate");
    const std::string body = generated ? GeneratedBody(item["generate"])
                                       : ReadBytes(Corpus(item["file"]));
    const std::string method = generated && item["generate"] == "invalid_utf8_method"
                                   ? "\xff\xfe"
                                   : item["method"].get<std::string>();
    ExpectRefusedByDaemon(method, body, item, item["field"]);
  }
  EXPECT_EQ(daemon_->Call("list", "{}").body["total"], 0);
}

}  // namespace
}  // namespace foid::testing
