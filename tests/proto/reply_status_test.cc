#include "proto/reply_status.h"

#include <string>

#include <gtest/gtest.h>

namespace foid::transport {
namespace {

TEST(ReplyStatusTest, WireValuesAreFixed) {
  EXPECT_EQ(static_cast<int>(ReplyStatus::kOk), 0);
  EXPECT_EQ(static_cast<int>(ReplyStatus::kJobFailed), 1);
  EXPECT_EQ(static_cast<int>(ReplyStatus::kInvalidRequest), 2);
  EXPECT_EQ(static_cast<int>(ReplyStatus::kInternalError), 3);
  EXPECT_EQ(static_cast<int>(ReplyStatus::kNotFound), 4);
  EXPECT_EQ(static_cast<int>(ReplyStatus::kUnavailable), 5);
  EXPECT_EQ(static_cast<int>(ReplyStatus::kNotPermitted), 6);
}

TEST(ReplyStatusTest, ToStringNamesEveryValueAndUnknownOnes) {
  EXPECT_EQ(std::string(ToString(ReplyStatus::kOk)), "ok");
  EXPECT_EQ(std::string(ToString(ReplyStatus::kJobFailed)), "job-failed");
  EXPECT_EQ(std::string(ToString(ReplyStatus::kInvalidRequest)), "invalid-request");
  EXPECT_EQ(std::string(ToString(ReplyStatus::kInternalError)), "internal-error");
  EXPECT_EQ(std::string(ToString(ReplyStatus::kNotFound)), "not-found");
  EXPECT_EQ(std::string(ToString(ReplyStatus::kUnavailable)), "unavailable");
  EXPECT_EQ(std::string(ToString(ReplyStatus::kNotPermitted)), "not-permitted");
  EXPECT_EQ(std::string(ToString(static_cast<ReplyStatus>(42))), "unknown");
}

}  // namespace
}  // namespace foid::transport
