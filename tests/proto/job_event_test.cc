#include "proto/job_event_listener.h"

#include <chrono>
#include <optional>

#include <gtest/gtest.h>

#include "proto/request_server.h"
#include "tests/proto/late_events.h"
#include "tests/proto/loopback_domain.h"

namespace foid::transport {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

class JobEventTest : public ::testing::Test {
 protected:
  const std::uint32_t domain_id_ = test_support::UseLoopbackDomain();
  Participant daemon_participant_{domain_id_};
  Participant client_participant_{domain_id_};
  RequestServer server_{daemon_participant_};
};

// TRANSIENT_LOCAL: a listener created after three events of a job receives the latest one
// without another publish; any earlier one it sees first comes in order, nothing follows.
TEST_F(JobEventTest, LateSubscriberSeesTheLatestStateLast) {
  server_.PublishJobEvent({"job-1", "queued", 0.0, ""});
  server_.PublishJobEvent({"job-1", "running", 0.5, "half way"});
  server_.PublishJobEvent({"job-1", "done", 1.0, "finished"});

  JobEventListener listener(client_participant_, "job-1");
  const auto seen = test_support::EventsUntilState(listener, "done", seconds(10), 3);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back().job_id, "job-1");
  EXPECT_EQ(seen.back().state, "done");
  EXPECT_EQ(seen.back().progress, 1.0);
  EXPECT_EQ(seen.back().message, "finished");
  EXPECT_TRUE(test_support::InPublicationOrder(seen, {"queued", "running", "done"}));
  EXPECT_FALSE(listener.WaitForEvent(milliseconds(300)).has_value());
}

TEST_F(JobEventTest, ListenerSeesOnlyItsJob) {
  server_.PublishJobEvent({"job-other", "running", 0.25, ""});
  JobEventListener listener(client_participant_, "job-mine");
  EXPECT_FALSE(listener.WaitForEvent(milliseconds(300)).has_value());

  server_.PublishJobEvent({"job-other", "done", 1.0, ""});
  server_.PublishJobEvent({"job-mine", "running", 0.75, ""});
  const auto event = listener.WaitForEvent(seconds(10));
  ASSERT_TRUE(event.has_value());
  EXPECT_EQ(event->job_id, "job-mine");
  EXPECT_EQ(event->progress, 0.75);
  EXPECT_FALSE(listener.WaitForEvent(milliseconds(300)).has_value());
}

TEST_F(JobEventTest, LiveListenerGetsEachNewEvent) {
  JobEventListener listener(client_participant_, "job-2");
  EXPECT_FALSE(listener.WaitForEvent(milliseconds(100)).has_value());
  for (const char* state : {"queued", "running", "done"}) {
    server_.PublishJobEvent({"job-2", state, 0.0, ""});
    const auto event = listener.WaitForEvent(seconds(10));
    ASSERT_TRUE(event.has_value());
    EXPECT_EQ(event->state, state);
  }
}

TEST_F(JobEventTest, TwoListenersOfOneJobBothSeeIt) {
  JobEventListener first(client_participant_, "job-3");
  JobEventListener second(client_participant_, "job-3");
  server_.PublishJobEvent({"job-3", "cancelled", 0.1, "by user"});
  for (JobEventListener* listener : {&first, &second}) {
    const auto event = listener->WaitForEvent(seconds(10));
    ASSERT_TRUE(event.has_value());
    EXPECT_EQ(event->state, "cancelled");
  }
}

}  // namespace
}  // namespace foid::transport
