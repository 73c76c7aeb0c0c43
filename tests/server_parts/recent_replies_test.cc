#include "server/recent_replies.h"

#include <thread>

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
  RecentReplies recent(/*capacity=*/8, /*lifetime=*/std::chrono::seconds(1));
  recent.Remember(Refusal("r1"));
  EXPECT_TRUE(recent.Find("r1", "c").has_value());
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  EXPECT_FALSE(recent.Find("r1", "c").has_value());
}

}  // namespace
}  // namespace foid::server
