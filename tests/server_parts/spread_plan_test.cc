#include "server/spread_plan.h"

#include <gtest/gtest.h>

namespace foid::server {
namespace {

transport::DaemonAnnouncementMessage Peer(std::string id, int workers, int queued, int running) {
  return {std::move(id), "host", workers, queued, running, "1", 0};
}

TEST(SpreadPlan, NoPeersOrOneUnitKeepTheJobWhole) {
  EXPECT_TRUE(PlanParts(100, 2, {}).empty());
  EXPECT_TRUE(PlanParts(1, 2, {Peer("b", 2, 0, 0)}).empty());
  EXPECT_TRUE(PlanParts(100, 2, {Peer("b", 0, 0, 0)}).empty());  // announces no workers
}

// Shares follow workers: 100 units over 2 + 2 + 4 workers are 25 (kept here, first), then
// the least loaded peer's, then the next; the rounding stays here.
TEST(SpreadPlan, SharesFollowWorkersLeastLoadedFirst) {
  const std::vector<store::NewPart> parts =
      PlanParts(100, 2, {Peer("b", 2, 3, 1), Peer("c", 4, 0, 1)});
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].daemon, "c");  // load 1/4 before b's 4/2
  EXPECT_EQ(parts[0].first_unit, 25);
  EXPECT_EQ(parts[0].unit_count, 50);
  EXPECT_EQ(parts[1].daemon, "b");
  EXPECT_EQ(parts[1].first_unit, 75);
  EXPECT_EQ(parts[1].unit_count, 25);
  const std::vector<store::NewPart> odd = PlanParts(10, 2, {Peer("b", 2, 0, 0), Peer("c", 2, 0, 0)});
  ASSERT_EQ(odd.size(), 2u);
  EXPECT_EQ(odd[0].first_unit, 4);  // 10 · 2/6 = 3.33 → 3 each, 4 here
  EXPECT_EQ(odd[1].first_unit + odd[1].unit_count, 10);
}

TEST(SpreadPlan, TooSmallASharePlacesNothingOnThatPeer) {
  const std::vector<store::NewPart> parts = PlanParts(3, 8, {Peer("b", 1, 0, 0), Peer("c", 8, 0, 0)});
  ASSERT_EQ(parts.size(), 1u);  // b's 3 · 1/17 rounds to 0
  EXPECT_EQ(parts[0].daemon, "c");
  EXPECT_EQ(parts[0].first_unit, 2);
  EXPECT_EQ(parts[0].unit_count, 1);
}

TEST(SpreadPlan, PartRequestIdsAreStable) {
  EXPECT_EQ(PartRequestId("d1", "0123456789abcdef", 2), "part:d1:0123456789abcdef:2");
}

TEST(SpreadPlan, APartsRequestIdNamesItsParent) {
  EXPECT_EQ(PartOf(PartRequestId("host-1.a", "0123456789abcdef", 12)), "host-1.a:0123456789abcdef");
  for (const char* other : {"", "part:", "part:x", "0123-uuid", "Part:d1:j:0", "xpart:d1:j:0"})
    EXPECT_EQ(PartOf(other), "") << other;
}

}  // namespace
}  // namespace foid::server
