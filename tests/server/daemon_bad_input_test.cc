// Bad input reaches the real daemon over DDS: every request gets an error reply that names the
// field and the rule, the daemon stays up, and nothing it accepted is lost.

#include <string>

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

  // Checks the reply is an error on `field` whose rule begins with `rule_start`, both in the
  // body and in the reply's error text, and that the daemon still answers afterwards.
  void ExpectRejected(const DaemonProcess::Reply& reply, int status, const std::string& field,
                      const std::string& rule_start) {
    EXPECT_EQ(reply.status, status) << reply.body.dump();
    EXPECT_EQ(reply.body["error"]["field"], field) << reply.body.dump();
    const std::string rule = reply.body["error"]["rule"].is_string()
                                 ? reply.body["error"]["rule"].get<std::string>()
                                 : std::string();
    EXPECT_EQ(rule.rfind(rule_start, 0), 0u) << reply.body.dump();
    EXPECT_EQ(reply.error, field + ": " + rule);
    EXPECT_EQ(daemon_.Call("health", "{}").status, kOk) << daemon_.Log();
  }

  DaemonProcess daemon_;
};

TEST_F(DaemonBadInput, MalformedJsonIsRejected) {
  ExpectRejected(daemon_.Call("submit", "{\"kind\": \"design\","), kInvalidRequest, "body",
                 "must be JSON");
  ExpectRejected(daemon_.Call("status", "[1, 2"), kInvalidRequest, "body", "must be JSON");
}

TEST_F(DaemonBadInput, AnUnknownMethodIsRejected) {
  ExpectRejected(daemon_.Call("drop_tables", "{}"), kInvalidRequest, "method",
                 "must be submit, status, result, list, query, cancel, health, prune, backup, "
                 "find_requests, campaign_start, campaign_add or campaign_show (got \"drop_tables\")");
}

TEST_F(DaemonBadInput, ABodyOverSixteenMebibytesIsRejected) {
  const std::string body = "\"" + std::string((16u << 20) + 1, 'x') + "\"";
  ExpectRejected(daemon_.Call("submit", body, std::chrono::seconds(60)), kInvalidRequest, "body",
                 "must be at most 16 MiB (got " + std::to_string(body.size()) + " bytes)");
}

TEST_F(DaemonBadInput, AnInvalidSpecIsRejectedByTheFieldItBreaksAndNotStored) {
  json spec = ReadExample("design_alpha_1.0.json");
  spec["plant"]["alpha"] = -0.5;
  ExpectRejected(daemon_.Call("submit", spec.dump()), kInvalidRequest, "plant.alpha",
                 "must be > 0 (got -0.5)");
  spec = ReadExample("design_alpha_1.0.json");
  spec["sampling_tme"] = 0.05;
  ExpectRejected(daemon_.Call("submit", spec.dump()), kInvalidRequest, "sampling_tme",
                 "is not a known field here; did you mean \"sampling_time\"?");
  spec = ReadExample("design_alpha_1.0.json");
  spec["kind"] = "desing";
  ExpectRejected(daemon_.Call("submit", spec.dump()), kInvalidRequest, "kind",
                 R"(must be "simulate", "identify", "design", "experiment", "advise" or )"
                 R"("campaign" (got "desing"); did you mean "design"?)");
  ExpectRejected(daemon_.Call("submit", "[]"), kInvalidRequest, "(document)",
                 "must be a JSON object (got array)");
  EXPECT_EQ(daemon_.Call("list", "{}").body["total"], 0);
}

TEST_F(DaemonBadInput, AnUnknownJobIdIsNotFound) {
  for (const std::string method : {"status", "result", "cancel"})
    ExpectRejected(daemon_.Call(method, R"({"job": "0123456789abcdef"})"), kNotFound, "job",
                   "no job has the id 0123456789abcdef");
  ExpectRejected(daemon_.Call("status", "{}"), kInvalidRequest, "job", "is required");
  ExpectRejected(daemon_.Call("status", R"({"job": 7})"), kInvalidRequest, "job",
                 "must be a string (got number)");
}

TEST_F(DaemonBadInput, BadQueryFiltersAreRejected) {
  ExpectRejected(daemon_.Call("query", R"({"alpha_min": "low"})"), kInvalidRequest, "alpha_min",
                 "must be a number (got string)");
  ExpectRejected(daemon_.Call("query", R"({"status": "finished"})"), kInvalidRequest, "status",
                 "must be queued, running, done, failed or cancelled (got \"finished\")");
  ExpectRejected(daemon_.Call("query", R"({"kind": "bake"})"), kInvalidRequest, "kind",
                 R"(must be "simulate", )");
  ExpectRejected(daemon_.Call("query", R"({"limit": 0})"), kInvalidRequest, "limit",
                 "must be from 1 to 1000 (got 0)");
  ExpectRejected(daemon_.Call("query", R"({"created_after": "yesterday"})"), kInvalidRequest,
                 "created_after",
                 "must be a UTC time such as 2026-12-14, 2026-12-14T14:03:07Z or unix seconds "
                 "(got \"yesterday\")");
  ExpectRejected(daemon_.Call("query", R"({"alpha_min": 2, "alpha_max": 1})"), kInvalidRequest,
                 "alpha_min", "the lower end must not exceed the upper end");
  ExpectRejected(daemon_.Call("list", R"({"where": "alpha=1"})"), kInvalidRequest, "where",
                 "is not a known field here");
}

TEST_F(DaemonBadInput, TheResultOfAnUnfinishedJobIsNotAvailableYet) {
  json spec = ReadExample("paper_experiment_alpha_0.9.json");
  spec["experiment"]["runs"] = 3000;
  const DaemonProcess::Reply submitted = daemon_.Call("submit", spec.dump());
  ASSERT_EQ(submitted.status, kOk);
  const std::string job = submitted.body["job"].get<std::string>();
  const DaemonProcess::Reply result = daemon_.Call("result", json{{"job", job}}.dump());
  ExpectRejected(result, kUnavailable, "job", "has not finished (it is ");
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
