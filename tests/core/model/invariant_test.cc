// FOID_INVARIANT and FOID_UNREACHABLE: a broken invariant names its place and condition on
// stderr before the abort, which is all a worker's SIGABRT leaves in foidd's log.

#include "core/invariant.h"

#include <gtest/gtest.h>

namespace foid {
namespace {

int Half(int even) {
  FOID_INVARIANT(even % 2 == 0);
  return even / 2;
}

TEST(InvariantDeathTest, AHoldingInvariantLetsTheCodeRun) { EXPECT_EQ(Half(8), 4); }

TEST(InvariantDeathTest, ABrokenInvariantPrintsFileLineAndConditionThenAborts) {
  EXPECT_DEATH(Half(7), "foid: invariant failed at .*invariant_test\\.cc:12: even % 2 == 0");
}

TEST(InvariantDeathTest, AnUnreachablePlaceSaysWhyItShouldNotHaveBeenReached) {
  EXPECT_DEATH(FOID_UNREACHABLE("a Colour outside the enum"),
               "foid: invariant failed at .*invariant_test\\.cc:.*: a Colour outside the enum");
}

}  // namespace
}  // namespace foid
