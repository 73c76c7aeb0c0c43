// Bad input reaches the real daemon over DDS: every request gets an error reply that names the
// field and the rule, the daemon stays up, and nothing it accepted is lost.

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"

namespace foid::testing {
namespace {

using nlohmann::json;

constexpr int kOk = 0;
constexpr int kInvalidRequest = 2;
constexpr int kNotFound = 4;
constexpr int kUnavailable = 5;

class DaemonBadInput : public ::testing::Test {
 protected:
  void SetUp() override { daemon_.Start(); }

  // Checks the reply is an error on `field`, and that the daemon still answers afterwards.
  void ExpectRejected(const DaemonProcess::Reply& reply, int status, const std::string& field) {
    EXPECT_EQ(reply.status, status) << reply.body.dump();
    EXPECT_EQ(reply.body["error"]["field"], field) << reply.body.dump();
    EXPECT_FALSE(reply.body["error"]["rule"].get<std::string>().empty());
    EXPECT_EQ(reply.error.rfind(field + ": ", 0), 0u) << reply.error;
    EXPECT_EQ(daemon_.Call("health", "{}").status, kOk) << daemon_.Log();
  }

  DaemonProcess daemon_;
};

TEST_F(DaemonBadInput, MalformedJsonIsRejected) {
  ExpectRejected(daemon_.Call("submit", "{\"kind\": \"design\","), kInvalidRequest, "body");
  ExpectRejected(daemon_.Call("status", "[1, 2"), kInvalidRequest, "body");
}

TEST_F(DaemonBadInput, AnUnknownMethodIsRejected) {
  ExpectRejected(daemon_.Call("drop_tables", "{}"), kInvalidRequest, "method");
}

TEST_F(DaemonBadInput, ABodyOverSixteenMebibytesIsRejected) {
  const std::string body = "\"" + std::string((16u << 20) + 1, 'x') + "\"";
  ExpectRejected(daemon_.Call("submit", body, std::chrono::seconds(60)), kInvalidRequest, "body");
}

TEST_F(DaemonBadInput, AnInvalidSpecIsRejectedByTheFieldItBreaksAndNotStored) {
  json spec = ReadExample("design_alpha_1.0.json");
  spec["plant"]["alpha"] = -0.5;
  ExpectRejected(daemon_.Call("submit", spec.dump()), kInvalidRequest, "plant.alpha");
  spec = ReadExample("design_alpha_1.0.json");
  spec["sampling_tme"] = 0.05;
  ExpectRejected(daemon_.Call("submit", spec.dump()), kInvalidRequest, "sampling_tme");
  ExpectRejected(daemon_.Call("submit", "[]"), kInvalidRequest, "(document)");
  EXPECT_EQ(daemon_.Call("list", "{}").body["total"], 0);
}

TEST_F(DaemonBadInput, AnUnknownJobIdIsNotFound) {
  for (const std::string method : {"status", "result", "cancel"})
    ExpectRejected(daemon_.Call(method, R"({"job": "0123456789abcdef"})"), kNotFound, "job");
  ExpectRejected(daemon_.Call("status", "{}"), kInvalidRequest, "job");
  ExpectRejected(daemon_.Call("status", R"({"job": 7})"), kInvalidRequest, "job");
}

TEST_F(DaemonBadInput, BadQueryFiltersAreRejected) {
  ExpectRejected(daemon_.Call("query", R"({"alpha_min": "low"})"), kInvalidRequest, "alpha_min");
  ExpectRejected(daemon_.Call("query", R"({"status": "finished"})"), kInvalidRequest, "status");
  ExpectRejected(daemon_.Call("query", R"({"limit": 0})"), kInvalidRequest, "limit");
  ExpectRejected(daemon_.Call("query", R"({"created_after": "yesterday"})"), kInvalidRequest,
                 "created_after");
  ExpectRejected(daemon_.Call("query", R"({"alpha_min": 2, "alpha_max": 1})"), kInvalidRequest,
                 "alpha_min");
  ExpectRejected(daemon_.Call("list", R"({"where": "alpha=1"})"), kInvalidRequest, "where");
}

TEST_F(DaemonBadInput, TheResultOfAnUnfinishedJobIsNotAvailableYet) {
  json spec = ReadExample("paper_experiment_alpha_0.9.json");
  spec["experiment"]["runs"] = 3000;
  const DaemonProcess::Reply submitted = daemon_.Call("submit", spec.dump());
  ASSERT_EQ(submitted.status, kOk);
  const std::string job = submitted.body["job"].get<std::string>();
  const DaemonProcess::Reply result = daemon_.Call("result", json{{"job", job}}.dump());
  ExpectRejected(result, kUnavailable, "job");
  EXPECT_TRUE(result.body["status"]["state"] == "queued" || result.body["status"]["state"] == "running");
  EXPECT_EQ(daemon_.Call("cancel", json{{"job", job}}.dump()).status, kOk);
}

TEST_F(DaemonBadInput, ASecondDaemonOnTheSameDatabaseIsRefused) {
  const ProgramRun second = RunProgram({FOIDD, "--db", daemon_.database(), "--domain",
                                        std::to_string(daemon_.domain() % 232 + 1),
                                        "--worker-executable", FOID_WORKER});
  EXPECT_EQ(second.exit_code, 3);
  EXPECT_EQ(daemon_.Call("health", "{}").status, kOk);
}

// After all of the above, the accepted jobs are all there and a good submit still works.
TEST_F(DaemonBadInput, NothingAcceptedIsLostAmongBadRequests) {
  const json spec = ReadExample("design_alpha_1.0.json");
  std::vector<std::string> accepted;
  for (int round = 0; round < 3; ++round) {
    EXPECT_EQ(daemon_.Call("submit", "{").status, kInvalidRequest);
    const DaemonProcess::Reply good = daemon_.Call("submit", spec.dump());
    ASSERT_EQ(good.status, kOk);
    accepted.push_back(good.body["job"].get<std::string>());
    EXPECT_EQ(daemon_.Call("nonsense", "").status, kInvalidRequest);
  }
  EXPECT_EQ(daemon_.Call("list", "{}").body["total"], 3);
  for (const std::string& job : accepted)
    EXPECT_EQ(daemon_.Call("status", json{{"job", job}}.dump()).status, kOk);
}

}  // namespace
}  // namespace foid::testing
