#include "server/disk_full_spell.h"

#include <gtest/gtest.h>

namespace foid::server {
namespace {

using Clock = DiskFullSpell::Clock;
using std::chrono::milliseconds;

const Clock::time_point kStart{};  // the tests pass time in; no clock is read

TEST(DiskFullSpell, TheFirstFailureBeginsTheSpellAndOnlyIt) {
  DiskFullSpell spell;
  EXPECT_FALSE(spell.active());
  EXPECT_TRUE(spell.RetryDue(kStart));
  EXPECT_TRUE(spell.Failed(kStart));
  EXPECT_TRUE(spell.active());
  EXPECT_FALSE(spell.Failed(kStart + milliseconds(1)));  // the same pass
  EXPECT_FALSE(spell.Failed(kStart + DiskFullSpell::kFirstRetry));  // the retry's pass
}

TEST(DiskFullSpell, RetriesBackOffByDoublingUpToTheLongestWait) {
  DiskFullSpell spell;
  Clock::time_point now = kStart;
  spell.Failed(now);
  Clock::duration expected = DiskFullSpell::kFirstRetry;
  for (int retry = 0; retry < 10; ++retry) {
    EXPECT_EQ(spell.next_retry() - now, expected) << "retry " << retry;
    EXPECT_FALSE(spell.RetryDue(spell.next_retry() - milliseconds(1)));
    now = spell.next_retry();
    EXPECT_TRUE(spell.RetryDue(now));
    spell.Failed(now);
    expected = std::min(expected * 2, DiskFullSpell::kLongestRetry);
  }
  EXPECT_EQ(spell.next_retry() - now, DiskFullSpell::kLongestRetry);
}

TEST(DiskFullSpell, EndedReportsHowLongItLastedAndStartsAfresh) {
  DiskFullSpell spell;
  EXPECT_FALSE(spell.Ended(kStart).has_value());
  spell.Failed(kStart);
  spell.Failed(kStart + DiskFullSpell::kFirstRetry);
  const std::optional<Clock::duration> lasted = spell.Ended(kStart + milliseconds(3200));
  ASSERT_TRUE(lasted.has_value());
  EXPECT_EQ(*lasted, milliseconds(3200));
  EXPECT_FALSE(spell.active());
  EXPECT_TRUE(spell.RetryDue(kStart));
  // A new spell waits the first retry again, not the last one.
  const Clock::time_point again = kStart + std::chrono::seconds(10);
  EXPECT_TRUE(spell.Failed(again));
  EXPECT_EQ(spell.next_retry() - again, DiskFullSpell::kFirstRetry);
}

}  // namespace
}  // namespace foid::server
