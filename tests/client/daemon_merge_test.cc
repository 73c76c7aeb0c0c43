// client/daemon_merge: how replies of several daemons become one service's reply, checked on
// hand-written replies whose merged form is worked out below.
#include "client/daemon_merge.h"

#include <gtest/gtest.h>

namespace foid::client {
namespace {

using nlohmann::json;
using transport::ReplyStatus;

json Row(const std::string& job, const std::string& created_at) {
  return {{"job", job}, {"created_at", created_at}, {"state", "done"}};
}

DaemonReply Page(std::vector<json> rows, int total) {
  return {ReplyStatus::kOk, {{"jobs", rows}, {"total", total}, {"limit", 3}, {"offset", 0}}};
}

TEST(DaemonMerge, PagesMergeNewestFirstAndCutToTheAskedWindow) {
  // Each daemon was asked for its first offset + limit = 3 rows.
  const std::map<std::string, DaemonReply> replies = {
      {"a", Page({Row("a3", "2026-01-01T00:00:05.000Z"), Row("a2", "2026-01-01T00:00:03.000Z"),
                  Row("a1", "2026-01-01T00:00:01.000Z")}, 7)},
      {"b", Page({Row("b2", "2026-01-01T00:00:04.000Z"), Row("b1", "2026-01-01T00:00:03.000Z")}, 2)}};
  // All five by time: a3 (5 s), b2 (4 s), then a2 and b1 at 3 s (job id descending: b1, a2),
  // a1 (1 s). Offset 1, limit 2: b2, b1.
  const DaemonReply merged = MergePages(replies, 1, 2);
  ASSERT_EQ(merged.status, ReplyStatus::kOk);
  ASSERT_EQ(merged.body["jobs"].size(), 2u);
  EXPECT_EQ(merged.body["jobs"][0]["job"], "b2");
  EXPECT_EQ(merged.body["jobs"][0]["daemon"], "b");
  EXPECT_EQ(merged.body["jobs"][1]["job"], "b1");
  EXPECT_EQ(merged.body["total"], 9);
  EXPECT_EQ(merged.body["offset"], 1);
  EXPECT_EQ(merged.body["limit"], 2);
}

TEST(DaemonMerge, AnInvalidQueryFailsAsWithOneDaemon) {
  const DaemonReply refused{ReplyStatus::kInvalidRequest, {{"error", {{"field", "kind"}, {"rule", "r"}}}}};
  const DaemonReply merged = MergePages({{"a", Page({}, 0)}, {"b", refused}}, 0, 20);
  EXPECT_EQ(merged.status, ReplyStatus::kInvalidRequest);
  EXPECT_EQ(merged.body, refused.body);
}

TEST(DaemonMerge, AJobCallIsAnsweredByTheDaemonHoldingTheJob) {
  const DaemonReply missing{ReplyStatus::kNotFound, {{"error", {{"field", "job"}}}}};
  const DaemonReply pending{ReplyStatus::kUnavailable, {{"status", {{"state", "running"}}}}};
  EXPECT_EQ(OwnerReply({{"a", missing}, {"b", pending}, {"c", missing}}), "b");
  EXPECT_EQ(OwnerReply({{"a", missing}, {"c", missing}}), "a");
}

TEST(DaemonMerge, HealthListsEachDaemonAndSumsTheService) {
  const auto health = [](const std::string& id, int queued, int total_workers) {
    return DaemonReply{ReplyStatus::kOk,
                       {{"daemon", {{"id", id}}},
                        {"workers", {{"total", total_workers}, {"busy", 1}}},
                        {"jobs", {{"queued", queued}, {"running", 1}, {"done", 2}, {"failed", 0},
                                  {"cancelled", 0}}}}};
  };
  const DaemonReply merged = MergeHealth({{"a", health("a", 3, 2)}, {"b", health("b", 4, 1)}});
  EXPECT_EQ(merged.body["daemon"]["id"], "a");  // one daemon's document, as with one daemon
  ASSERT_EQ(merged.body["daemons"].size(), 2u);
  EXPECT_EQ(merged.body["service"]["daemons"], 2);
  EXPECT_EQ(merged.body["service"]["jobs"]["queued"], 7);
  EXPECT_EQ(merged.body["service"]["jobs"]["done"], 4);
  EXPECT_EQ(merged.body["service"]["workers"]["total"], 3);
  EXPECT_EQ(merged.body["service"]["workers"]["busy"], 2);
}

}  // namespace
}  // namespace foid::client
