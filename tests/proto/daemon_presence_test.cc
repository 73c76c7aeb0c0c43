// The daemon directory's completeness rule (PeerListsComplete) on its own, the peer lists
// through DDS between announcers and a directory, and a hostile announcement's peer list.

#include "proto/daemon_presence.h"

#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "proto/wire_codec.h"
#include "tests/proto/loopback_domain.h"

namespace foid::transport {
namespace {

using std::chrono::milliseconds;
using std::chrono::minutes;
using std::chrono::seconds;

DaemonEntry Entry(const std::string& id, std::vector<std::string> peers, bool alive = true) {
  DaemonEntry entry;
  entry.announcement.id = id;
  entry.announcement.peers = std::move(peers);
  entry.alive = alive;
  entry.withdrawn = !alive;
  return entry;
}

DaemonAnnouncementMessage Announcement(const std::string& id, std::vector<std::string> peers) {
  return {id, "host-" + id, 2, 0, 0, "test", 1.0, std::move(peers)};
}

TEST(PeerListsComplete, NeedsALiveDaemon) {
  EXPECT_FALSE(PeerListsComplete({}));
  EXPECT_FALSE(PeerListsComplete({Entry("a", {"a"}, /*alive=*/false)}));
}

TEST(PeerListsComplete, HoldsWhenEveryNamedDaemonIsKnown) {
  EXPECT_TRUE(PeerListsComplete({Entry("a", {"a"})}));
  EXPECT_TRUE(PeerListsComplete({Entry("a", {"a", "b"}), Entry("b", {"a", "b"})}));
  // A daemon named by a peer that has since stopped is known: its withdrawal was seen.
  EXPECT_TRUE(PeerListsComplete({Entry("a", {"a", "b"}), Entry("b", {}, /*alive=*/false)}));
}

TEST(PeerListsComplete, FailsOnADaemonNotYetSeen) {
  EXPECT_FALSE(PeerListsComplete({Entry("a", {"a", "b"})}));
  EXPECT_FALSE(PeerListsComplete({Entry("a", {"a", "b"}), Entry("b", {"a", "b", "c"})}));
}

TEST(PeerListsComplete, FailsOnADaemonWhoseDiscoveryHadNotSettled) {
  // b announced before its own discovery settled: there may be daemons only b has met.
  EXPECT_FALSE(PeerListsComplete({Entry("a", {"a", "b"}), Entry("b", {})}));
}

class DaemonPresenceTest : public ::testing::Test {
 protected:
  const std::uint32_t domain_id_ = test_support::UseLoopbackDomain();
  Participant daemon_a_{domain_id_};
  Participant daemon_b_{domain_id_};
  Participant client_{domain_id_};
};

// Two daemons that list each other: a reader is done as soon as it holds both, without the
// settle window (ten minutes here, so that only completeness can end the wait in time).
TEST_F(DaemonPresenceTest, PeerListsThatNameEveryDaemonEndTheWait) {
  DaemonAnnouncer a(daemon_a_);
  DaemonAnnouncer b(daemon_b_);
  a.Publish(Announcement("a", {"a", "b"}));
  b.Publish(Announcement("b", {"a", "b"}));
  DaemonDirectory directory(client_);
  EXPECT_EQ(directory.WaitForDaemons(seconds(60), minutes(10)), DaemonsFound::kComplete);
  const std::vector<DaemonEntry> entries = directory.Entries();
  ASSERT_EQ(entries.size(), 2u);
  for (const DaemonEntry& entry : entries) {
    EXPECT_TRUE(entry.alive);
    EXPECT_EQ(entry.announcement.peers, (std::vector<std::string>{"a", "b"}));
  }
}

TEST_F(DaemonPresenceTest, AnAnnouncementWithoutAPeerListWaitsToSettle) {
  DaemonAnnouncer a(daemon_a_);
  a.Publish(Announcement("a", {}));
  DaemonDirectory directory(client_);
  EXPECT_EQ(directory.WaitForDaemons(seconds(60), milliseconds(50)), DaemonsFound::kSettled);
}

// a names b, which never announces: neither complete nor settled (ten minutes) at the timeout.
TEST_F(DaemonPresenceTest, APeerNamedButNeverSeenRunsToTheTimeout) {
  DaemonAnnouncer a(daemon_a_);
  a.Publish(Announcement("a", {"a", "b"}));
  DaemonDirectory directory(client_);
  EXPECT_EQ(directory.WaitForDaemons(milliseconds(500), minutes(10)), DaemonsFound::kAtTimeout);
  ASSERT_EQ(directory.Live().size(), 1u);
}

TEST_F(DaemonPresenceTest, NoDaemonIsNone) {
  DaemonDirectory directory(client_);
  EXPECT_EQ(directory.WaitForDaemons(milliseconds(200), milliseconds(50)), DaemonsFound::kNone);
}

// Any program on the domain may write the announcement topic: a list longer than
// kMaxAnnouncedPeers reads as no list, and null strings read as "".
TEST(DaemonAnnouncementWire, AnOverlongPeerListReadsAsNone) {
  std::vector<char*> names(kMaxAnnouncedPeers + 1, const_cast<char*>("x"));
  foid_wire_DaemonAnnouncement sample{};
  sample.peers._length = sample.peers._maximum = static_cast<uint32_t>(names.size());
  sample.peers._buffer = names.data();
  EXPECT_TRUE(FromWire(sample).peers.empty());
  sample.peers._length = static_cast<uint32_t>(kMaxAnnouncedPeers);
  EXPECT_EQ(FromWire(sample).peers.size(), kMaxAnnouncedPeers);
  std::vector<char*> nulls(2, nullptr);
  sample.peers._length = 2;
  sample.peers._buffer = nulls.data();
  EXPECT_EQ(FromWire(sample).peers, (std::vector<std::string>{"", ""}));
}

TEST(DaemonAnnouncementWire, PeerListsRoundTripThroughTheWireType) {
  const DaemonAnnouncementMessage message = Announcement("a", {"a", "b", "c"});
  std::vector<char*> views;
  const DaemonAnnouncementMessage copy = FromWire(ToWire(message, views));
  EXPECT_EQ(copy.id, "a");
  EXPECT_EQ(copy.peers, message.peers);
  EXPECT_TRUE(FromWire(ToWire(Announcement("a", {}), views)).peers.empty());
}

}  // namespace
}  // namespace foid::transport
