#include "server/store/job_state.h"

#include <gtest/gtest.h>

namespace foid::store {
namespace {

// The values are stored in the database: they must never change.
TEST(JobState, PersistedValuesAreFixed) {
  EXPECT_EQ(static_cast<int>(JobState::kQueued), 0);
  EXPECT_EQ(static_cast<int>(JobState::kRunning), 1);
  EXPECT_EQ(static_cast<int>(JobState::kDone), 2);
  EXPECT_EQ(static_cast<int>(JobState::kFailed), 3);
  EXPECT_EQ(static_cast<int>(JobState::kCancelled), 4);
}

TEST(JobState, NamesRoundTrip) {
  EXPECT_STREQ(ToString(JobState::kQueued), "queued");
  EXPECT_STREQ(ToString(JobState::kRunning), "running");
  EXPECT_STREQ(ToString(JobState::kDone), "done");
  EXPECT_STREQ(ToString(JobState::kFailed), "failed");
  EXPECT_STREQ(ToString(JobState::kCancelled), "cancelled");
  for (int value = 0; value <= 4; ++value) {
    const JobState state = *JobStateFromStoredValue(value);
    EXPECT_EQ(JobStateFromString(ToString(state)), state);
  }
}

TEST(JobState, RejectsUnknownNamesAndValues) {
  EXPECT_EQ(JobStateFromString("Queued"), std::nullopt);
  EXPECT_EQ(JobStateFromString(""), std::nullopt);
  EXPECT_EQ(JobStateFromString("canceled"), std::nullopt);
  EXPECT_EQ(JobStateFromStoredValue(-1), std::nullopt);
  EXPECT_EQ(JobStateFromStoredValue(5), std::nullopt);
}

TEST(JobState, OnlyDoneFailedCancelledAreTerminal) {
  EXPECT_FALSE(IsTerminal(JobState::kQueued));
  EXPECT_FALSE(IsTerminal(JobState::kRunning));
  EXPECT_TRUE(IsTerminal(JobState::kDone));
  EXPECT_TRUE(IsTerminal(JobState::kFailed));
  EXPECT_TRUE(IsTerminal(JobState::kCancelled));
}

}  // namespace
}  // namespace foid::store
