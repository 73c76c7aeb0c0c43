#include "tests/server/crowd_probe.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

#include "proto/participant.h"
#include "proto/request_client.h"
#include "proto/uuid.h"
#include "tests/server/flood_probe.h"

namespace foid::testing {
namespace {

using Clock = std::chrono::steady_clock;

double Milliseconds(Clock::duration duration) {
  return std::chrono::duration<double, std::milli>(duration).count();
}

// A client that joined: its participant and RequestClient, kept until the crowd is measured.
struct Joined {
  std::unique_ptr<transport::Participant> participant;
  std::unique_ptr<transport::RequestClient> client;
};

}  // namespace

CrowdObservation ObserveCrowd(DaemonProcess& daemon, int clients) {
  CrowdObservation observation;
  observation.clients = clients;
  observation.rss_before_kib = ResidentKib(daemon.pid());
  std::vector<Joined> joined(static_cast<std::size_t>(clients));
  std::mutex mutex;
  std::atomic<int> answered{0};
  const Clock::time_point start = Clock::now();
  Clock::time_point last_answer = start;
  std::vector<std::thread> threads;
  for (int i = 0; i < clients; ++i) {
    threads.emplace_back([&, i] {
      const Clock::time_point created = Clock::now();
      Joined& mine = joined[static_cast<std::size_t>(i)];
      mine.participant = std::make_unique<transport::Participant>(daemon.domain());
      mine.client = std::make_unique<transport::RequestClient>(*mine.participant,
                                                                transport::RandomUuid());
      const bool found = mine.client->WaitForService(std::chrono::seconds(60));
      const Clock::time_point matched = Clock::now();
      const auto reply = found ? mine.client->Call("health", "{}", std::chrono::seconds(60))
                               : std::nullopt;
      const Clock::time_point done = Clock::now();
      const std::lock_guard<std::mutex> lock(mutex);
      if (found) observation.discovery_ms.push_back(Milliseconds(matched - created));
      if (reply && reply->status == transport::ReplyStatus::kOk) {
        ++answered;
        observation.first_call_ms.push_back(Milliseconds(done - created));
        last_answer = std::max(last_answer, done);
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  observation.answered = answered.load();
  observation.all_answered_ms = Milliseconds(last_answer - start);
  observation.rss_with_crowd_kib = ResidentKib(daemon.pid());
  for (Joined& client : joined) {
    client.client.reset();
    client.participant.reset();
  }
  // Not a synchronization: what is measured is foidd's memory two seconds after the crowd
  // left (a clean leave is announced; foidd has then dropped their discovery data).
  std::this_thread::sleep_for(std::chrono::seconds(2));
  observation.rss_after_kib = ResidentKib(daemon.pid());
  return observation;
}

}  // namespace foid::testing
