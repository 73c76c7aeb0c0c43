#include "server/recent_replies.h"

#include <chrono>

#include <gtest/gtest.h>

namespace foid::server {
namespace {

using transport::ReplyMessage;
using transport::ReplyStatus;

ReplyMessage Refusal(const std::string& request_id, const std::string& client_id = "c") {
  return {request_id, client_id, ReplyStatus::kInvalidRequest, "body: must be JSON", "{}"};
}

TEST(RecentReplies, AnswersAResendOfARefusedRequestWithTheSameReply) {
  RecentReplies recent;
  EXPECT_FALSE(recent.Find("r1", "c").has_value());
  recent.Remember(Refusal("r1"));
  const auto found = recent.Find("r1", "c");
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->error, "body: must be JSON");
  EXPECT_FALSE(recent.Find("r1", "another client").has_value());
}

TEST(RecentReplies, KeepsOnlyInvalidRequestReplies) {
  RecentReplies recent;
  for (const ReplyStatus status : {ReplyStatus::kOk, ReplyStatus::kInternalError,
                                   ReplyStatus::kNotFound, ReplyStatus::kUnavailable}) {
    recent.Remember({"r", "c", status, "", "{}"});
    EXPECT_FALSE(recent.Find("r", "c").has_value()) << static_cast<int>(status);
  }
}

TEST(RecentReplies, RememberAnyStatusKeepsASuccessToo) {
  RecentReplies recent;
  recent.RememberAnyStatus({"r", "c", ReplyStatus::kOk, "", R"({"jobs":[]})"});
  const auto found = recent.Find("r", "c");
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->body, R"({"jobs":[]})");
}

TEST(RecentReplies, ForgetsTheOldestBeyondItsCapacity) {
  RecentReplies recent(/*capacity=*/2);
  recent.Remember(Refusal("r1"));
  recent.Remember(Refusal("r2"));
  recent.Remember(Refusal("r3"));
  EXPECT_FALSE(recent.Find("r1", "c").has_value());
  EXPECT_TRUE(recent.Find("r2", "c").has_value());
  EXPECT_TRUE(recent.Find("r3", "c").has_value());
}

TEST(RecentReplies, ForgetsAReplyAfterItsLifetime) {
  RecentReplies::Clock::time_point now{};  // a clock that moves only when the test moves it
  RecentReplies recent(/*capacity=*/8, /*lifetime=*/std::chrono::seconds(1), [&] { return now; });
  recent.Remember(Refusal("r1"));
  now += std::chrono::milliseconds(500);
  recent.Remember(Refusal("r2"));
  now += std::chrono::milliseconds(499);
  EXPECT_TRUE(recent.Find("r1", "c").has_value());  // 999 ms old
  now += std::chrono::milliseconds(1);
  EXPECT_FALSE(recent.Find("r1", "c").has_value());  // 1 s old: its lifetime is over
  EXPECT_TRUE(recent.Find("r2", "c").has_value());
  now += std::chrono::milliseconds(500);
  EXPECT_FALSE(recent.Find("r2", "c").has_value());
}

}  // namespace
}  // namespace foid::server
