// FairRequestQueue: senders served in turn, each bounded in requests, rate and bytes, and a
// flood reported once per spell. A fake clock moves time by hand.

#include "server/fair_request_queue.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

namespace foid::server {
namespace {

using Clock = FairRequestQueue::Clock;
using std::chrono::milliseconds;

transport::RequestMessage Request(const std::string& sender, const std::string& id,
                                  std::size_t body_bytes = 2) {
  transport::RequestMessage request;
  request.request_id = id;
  request.client_id = "client-of-" + sender;
  request.method = "health";
  request.body = std::string(body_bytes, ' ');
  request.sender = sender;
  return request;
}

class FairRequestQueueTest : public ::testing::Test {
 protected:
  FairRequestQueue Queue(FairnessLimits limits) {
    return FairRequestQueue(limits, [this] { return now_; });
  }
  std::vector<std::string> Drain(FairRequestQueue& queue) {
    std::vector<std::string> ids;
    while (std::optional<transport::RequestMessage> request = queue.Next())
      ids.push_back(request->request_id);
    return ids;
  }
  Clock::time_point now_{};
};

TEST_F(FairRequestQueueTest, AnotherSendersRequestIsServedRightAfterTheFloodersNextOne) {
  FairRequestQueue queue = Queue({});
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(queue.Add(Request("flooder", "f" + std::to_string(i))));
  ASSERT_TRUE(queue.Add(Request("client", "c0")));
  const std::vector<std::string> order = Drain(queue);
  ASSERT_EQ(order.size(), 101u);
  EXPECT_EQ(order[0], "f0");
  EXPECT_EQ(order[1], "c0");  // its turn comes after one of the flooder's, not after 100
  EXPECT_EQ(order[2], "f1");
  EXPECT_EQ(order.back(), "f99");  // each sender's own order is kept
}

TEST_F(FairRequestQueueTest, ASendersRequestsBeyondItsQueueAreDroppedAndReportedOncePerSpell) {
  FairnessLimits limits;
  limits.queued_per_sender = 8;
  FairRequestQueue queue = Queue(limits);
  int accepted = 0;
  for (int i = 0; i < 1000; ++i) accepted += queue.Add(Request("flooder", std::to_string(i)));
  EXPECT_EQ(accepted, 8);
  EXPECT_TRUE(queue.Add(Request("client", "c0")));  // others are not affected
  std::vector<std::string> notices = queue.TakeNotices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find("flooder sends requests faster than it is served (8 requests queued)"),
            std::string::npos)
      << notices[0];
  EXPECT_EQ(Drain(queue).size(), 9u);
  now_ += milliseconds(999);
  EXPECT_TRUE(queue.TakeNotices().empty());  // drained, but a wave may follow
  for (int i = 0; i < 9; ++i) queue.Add(Request("flooder", "wave" + std::to_string(i)));
  EXPECT_TRUE(queue.TakeNotices().empty());  // the same spell
  EXPECT_EQ(Drain(queue).size(), 8u);
  now_ += milliseconds(1000);
  notices = queue.TakeNotices();  // drained and a second without a drop: the spell's end
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find("flooder has slowed down: 993 of its requests were dropped"),
            std::string::npos)
      << notices[0];
  // A new spell is reported anew.
  for (int i = 0; i < 9; ++i) queue.Add(Request("flooder", "again" + std::to_string(i)));
  EXPECT_EQ(queue.TakeNotices().size(), 1u);
}

TEST_F(FairRequestQueueTest, ASenderIsServedAtMostAtItsRateAfterItsBurst) {
  FairnessLimits limits;
  limits.served_per_second = 10;
  limits.burst = 3;
  FairRequestQueue queue = Queue(limits);
  for (int i = 0; i < 6; ++i) queue.Add(Request("busy", std::to_string(i)));
  EXPECT_EQ(Drain(queue).size(), 3u);  // the burst
  ASSERT_TRUE(queue.ReadyIn().has_value());
  EXPECT_EQ(std::chrono::duration_cast<milliseconds>(*queue.ReadyIn()).count(), 100);
  now_ += milliseconds(99);
  EXPECT_FALSE(queue.Next().has_value());
  now_ += milliseconds(1);
  EXPECT_EQ(Drain(queue).size(), 1u);  // one token per 100 ms
  now_ += milliseconds(250);
  EXPECT_EQ(Drain(queue).size(), 2u);
  EXPECT_FALSE(queue.ReadyIn().has_value());  // nothing queued
}

TEST_F(FairRequestQueueTest, ARateLimitedSenderDoesNotHoldUpAnotherSendersTurn) {
  FairnessLimits limits;
  limits.served_per_second = 1;
  limits.burst = 1;
  FairRequestQueue queue = Queue(limits);
  for (const char* id : {"l0", "l1", "l2"}) queue.Add(Request("limited", id));
  ASSERT_EQ(queue.Next()->request_id, "l0");
  queue.Add(Request("other", "o0"));
  EXPECT_EQ(queue.Next()->request_id, "o0");  // l1 waits for its token, o0 does not
  EXPECT_FALSE(queue.Next().has_value());
}

TEST_F(FairRequestQueueTest, ASenderWithOneRequestWaitingIsNeverHeldByItsRate) {
  FairnessLimits limits;
  limits.served_per_second = 1;
  limits.burst = 1;
  FairRequestQueue queue = Queue(limits);
  // A client that waits for each reply: one request at a time, far faster than 1/s.
  for (int i = 0; i < 100; ++i) {
    queue.Add(Request("sequential", std::to_string(i)));
    ASSERT_EQ(queue.ReadyIn(), Clock::duration::zero());
    ASSERT_TRUE(queue.Next().has_value()) << "call " << i;
    now_ += milliseconds(1);
  }
  // Once it has a backlog, its rate holds it.
  for (int i = 0; i < 3; ++i) queue.Add(Request("sequential", "backlog" + std::to_string(i)));
  EXPECT_FALSE(queue.Next().has_value());
  now_ += milliseconds(1000);
  EXPECT_EQ(queue.Next()->request_id, "backlog0");
}

TEST_F(FairRequestQueueTest, WhenTheBytesAreFullTheSenderHoldingMostGivesUpItsNewestRequest) {
  FairnessLimits limits;
  limits.queued_bytes = 1000;
  FairRequestQueue queue = Queue(limits);
  ASSERT_TRUE(queue.Add(Request("heavy", "h0", 400)));
  ASSERT_TRUE(queue.Add(Request("heavy", "h1", 400)));
  ASSERT_TRUE(queue.Add(Request("light", "l0", 300)));  // h1 is dropped for it
  EXPECT_EQ(queue.queued(), 2u);
  EXPECT_FALSE(queue.Add(Request("heavy", "h2", 400)));  // the heaviest adding: itself dropped
  const std::vector<std::string> notices = queue.TakeNotices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find("heavy sends requests faster"), std::string::npos) << notices[0];
  EXPECT_EQ(Drain(queue), (std::vector<std::string>{"h0", "l0"}));
}

TEST_F(FairRequestQueueTest, ARequestWithoutAKnownSenderIsQueuedUnderItsClientId) {
  FairRequestQueue queue = Queue({});
  transport::RequestMessage a = Request("", "a");
  transport::RequestMessage b = Request("", "b");
  a.client_id = "one";
  b.client_id = "two";
  for (int i = 0; i < 3; ++i) {
    transport::RequestMessage more = a;
    more.request_id = "a" + std::to_string(i);
    queue.Add(more);
  }
  queue.Add(b);
  const std::vector<std::string> order = Drain(queue);
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order[1], "b");
}

TEST_F(FairRequestQueueTest, IdleSendersAreForgottenSoThatNewParticipantsCannotGrowItWithoutBound) {
  FairRequestQueue queue = Queue({});
  for (int i = 0; i < 20'000; ++i) {
    ASSERT_TRUE(queue.Add(Request("participant-" + std::to_string(i), std::to_string(i))));
    ASSERT_TRUE(queue.Next().has_value());
  }
  EXPECT_EQ(queue.queued(), 0u);
  EXPECT_LE(queue.tracked_senders(), 4097u);
  EXPECT_TRUE(queue.TakeNotices().empty());
}

}  // namespace
}  // namespace foid::server
