// The job events a late listener receives (TRANSIENT_LOCAL on the keyless JobEvent topic): the
// latest event of its job while that event is among the writer's last kJobEventHistory, and
// nothing once the job's events have been pushed out by newer ones, so that the daemon holds
// a bounded history whatever the number of jobs it has run (docs/limits-and-faults.md "Memory over many jobs").

#include <chrono>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "proto/job_event_listener.h"
#include "proto/qos.h"
#include "proto/request_server.h"
#include "tests/proto/loopback_domain.h"

namespace foid::transport {
namespace {

using std::chrono::milliseconds;

constexpr auto kGenerous = std::chrono::seconds(10);  // never reached when things work

// Of `jobs`, those whose event a listener created now receives (historical data included).
// Their listeners are created first, then one for `control_job`, whose event is among the
// writer's latest: once that one has its event, the writer has served its history to every
// listener made before it (the readers of one process match its writers, and get their
// history, as they are created), so an event missing from the others is not merely late.
std::set<std::string> JobsSeenByLateListeners(const Participant& participant,
                                              const std::vector<std::string>& jobs,
                                              const std::string& control_job) {
  std::vector<JobEventListener> listeners;
  for (const std::string& job : jobs) listeners.emplace_back(participant, job);
  JobEventListener control(participant, control_job);
  EXPECT_TRUE(control.WaitForEvent(kGenerous).has_value()) << control_job << ": no event";
  std::set<std::string> seen;
  for (JobEventListener& listener : listeners) {
    if (listener.WaitForEvent(milliseconds(20))) seen.insert(listener.job_id());
  }
  return seen;
}

TEST(JobEventHistory, ALateListenerGetsItsJobsLatestEventWhileItIsRecent) {
  const std::uint32_t domain = test_support::UseLoopbackDomain();
  Participant daemon(domain);
  Participant client(domain);
  RequestServer server(daemon);
  server.PublishJobEvent({"recent", "running", 0.25, ""});
  server.PublishJobEvent({"recent", "done", 1.0, "finished"});
  server.PublishJobEvent({"other", "queued", 0.0, ""});

  JobEventListener listener(client, "recent");
  const std::optional<JobEventMessage> event = listener.WaitForEvent(milliseconds(5000));
  ASSERT_TRUE(event.has_value());
  // Only the latest of the job's events (KEEP_LAST 1 after the job filter), not the other job's.
  EXPECT_EQ(event->job_id, "recent");
  EXPECT_EQ(event->state, "done");
  EXPECT_EQ(event->message, "finished");
  EXPECT_FALSE(listener.WaitForEvent(milliseconds(200)).has_value());
}

TEST(JobEventHistory, TheWriterKeepsOnlyTheLatestEventsOfAllJobs) {
  const std::uint32_t domain = test_support::UseLoopbackDomain();
  Participant daemon(domain);
  Participant client(domain);
  RequestServer server(daemon);
  // Two events per job: the first jobs' events fall out of the history, the last ones' stay.
  const int jobs = kJobEventHistory;  // 2 × jobs events: the older half is pushed out
  std::vector<std::string> oldest, newest;
  for (int job = 0; job < jobs; ++job) {
    const std::string id = "job-" + std::to_string(job);
    server.PublishJobEvent({id, "running", 0.5, ""});
    server.PublishJobEvent({id, "done", 1.0, ""});
    if (job < 8) oldest.push_back(id);
    if (job >= jobs - 8) newest.push_back(id);
  }
  const std::string latest = "job-" + std::to_string(jobs - 1);
  EXPECT_TRUE(JobsSeenByLateListeners(client, oldest, latest).empty());
  EXPECT_EQ(JobsSeenByLateListeners(client, newest, latest),
            std::set<std::string>(newest.begin(), newest.end()));
}

}  // namespace
}  // namespace foid::transport
