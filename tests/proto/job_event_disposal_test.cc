// The job events of finished jobs are disposed of after their grace period: counted both by
// the server's own registry and by what DDS itself still delivers to listeners that join
// late (TRANSIENT_LOCAL: they receive every instance the writer still holds).

#include <chrono>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "proto/job_event_listener.h"
#include "proto/request_server.h"
#include "tests/proto/loopback_domain.h"

namespace foid::transport {
namespace {

using std::chrono::milliseconds;

constexpr milliseconds kGrace(300);

// Of `jobs`, those whose event a listener created now receives (historical data included):
// every listener is created first, then given time to be matched and served.
std::set<std::string> JobsSeenByLateListeners(const Participant& participant,
                                              const std::vector<std::string>& jobs) {
  std::vector<JobEventListener> listeners;
  for (const std::string& job : jobs) listeners.emplace_back(participant, job);
  std::this_thread::sleep_for(milliseconds(1500));
  std::set<std::string> seen;
  for (JobEventListener& listener : listeners) {
    if (listener.WaitForEvent(milliseconds(20))) seen.insert(listener.job_id());
  }
  return seen;
}

TEST(JobEventDisposal, FinishedJobsLeaveTheWriterAfterTheirGracePeriod) {
  const std::uint32_t domain = test_support::UseLoopbackDomain();
  Participant daemon(domain);
  Participant client(domain);
  RequestServer server(daemon, kGrace);
  constexpr int kFinished = 40;
  std::vector<std::string> jobs = {"still-running"};
  for (int job = 0; job < kFinished; ++job) {
    const std::string id = "finished-" + std::to_string(job);
    jobs.push_back(id);
    server.PublishJobEvent({id, "running", 0.5, ""});
    server.PublishJobEvent({id, job % 2 == 0 ? "done" : "failed", 1.0, ""});
  }
  server.PublishJobEvent({"still-running", "running", 0.1, ""});
  EXPECT_EQ(server.job_event_instances(), kFinished + 1);
  EXPECT_EQ(server.DisposeFinishedJobEvents(), 0);  // within the grace period: all kept
  EXPECT_EQ(JobsSeenByLateListeners(client, jobs).size(), jobs.size());

  std::this_thread::sleep_for(kGrace);  // (the listeners above took longer already)
  EXPECT_EQ(server.DisposeFinishedJobEvents(), kFinished);
  EXPECT_EQ(server.job_event_instances(), 1);
  EXPECT_EQ(server.DisposeFinishedJobEvents(), 0);
  // DDS agrees: a reader that joins now receives the running job's event and no other.
  EXPECT_EQ(JobsSeenByLateListeners(client, jobs), std::set<std::string>{"still-running"});
}

}  // namespace
}  // namespace foid::transport
