// The service across the loopback network: the TestService runs in a process of its own
// (proto_test_service), so every sample really travels over UDP on lo.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <functional>
#include <future>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "proto/job_event_listener.h"
#include "proto/request_client.h"
#include "proto/uuid.h"
#include "tests/proto/echo_calls.h"
#include "tests/proto/loopback_domain.h"
#include "tests/proto/test_service.h"

extern char** environ;

namespace foid::transport {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;

constexpr auto kGenerous = seconds(20);  // never reached when things work

double Milliseconds(Clock::duration duration) {
  return std::chrono::duration<double, std::milli>(duration).count();
}

// proto_test_service in a child process whose standard input is a pipe from this one:
// closing the pipe stops it, and if this process dies the child stops too.
class ServiceProcess {
 public:
  explicit ServiceProcess(std::uint32_t domain_id) {
    int pipe_fds[2];
    if (pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);
    const std::string domain = std::to_string(domain_id);
    char* argv[] = {const_cast<char*>(FOID_PROTO_TEST_SERVICE), const_cast<char*>(domain.c_str()),
                    nullptr};
    const int spawned =
        posix_spawn(&pid_, FOID_PROTO_TEST_SERVICE, &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    close(pipe_fds[0]);
    if (spawned != 0) {
      close(pipe_fds[1]);
      throw std::runtime_error("posix_spawn " FOID_PROTO_TEST_SERVICE " failed");
    }
    stdin_ = pipe_fds[1];
  }

  ~ServiceProcess() {
    close(stdin_);
    int status = 0;
    const auto deadline = Clock::now() + seconds(10);
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (Clock::now() > deadline) {
        ADD_FAILURE() << "proto_test_service did not stop when its input closed";
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        return;
      }
      std::this_thread::sleep_for(milliseconds(10));
    }
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << "proto_test_service ended with status " << status;
  }

  ServiceProcess(const ServiceProcess&) = delete;
  ServiceProcess& operator=(const ServiceProcess&) = delete;

 private:
  pid_t pid_ = -1;
  int stdin_ = -1;
};

class LoopbackTest : public ::testing::Test {
 protected:
  const std::uint32_t domain_id_ = test_support::UseLoopbackDomain();
  ServiceProcess service_{domain_id_};
  Participant participant_{domain_id_};
};

TEST_F(LoopbackTest, DiscoveryAndRoundTripTime) {
  RequestClient client(participant_, RandomUuid());
  const auto start = Clock::now();
  ASSERT_TRUE(client.WaitForService(kGenerous));
  const auto discovery = Clock::now() - start;

  // The first call also waits for the service to discover this client's reply reader.
  const auto first_start = Clock::now();
  ASSERT_TRUE(client.Call("echo", "first", kGenerous, milliseconds(200)).has_value());
  const auto first_call = Clock::now() - first_start;
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(client.Call("echo", "warm-up", kGenerous).has_value());

  std::vector<double> round_trips_ms;
  for (int i = 0; i < 200; ++i) {
    const std::string body = R"({"call": )" + std::to_string(i) + "}";
    const auto call_start = Clock::now();
    const auto reply = client.Call("echo", body, kGenerous);
    round_trips_ms.push_back(Milliseconds(Clock::now() - call_start));
    ASSERT_TRUE(reply.has_value());
    ASSERT_EQ(reply->body, body);
  }
  std::sort(round_trips_ms.begin(), round_trips_ms.end());
  const double median = round_trips_ms[round_trips_ms.size() / 2];
  const double p90 = round_trips_ms[round_trips_ms.size() * 9 / 10];
  std::cout << "discovery " << Milliseconds(discovery) << " ms, first call "
            << Milliseconds(first_call) << " ms, round trip median " << median << " ms, p90 "
            << p90 << " ms, max " << round_trips_ms.back() << " ms (200 calls)\n";
  RecordProperty("round_trip_median_us", static_cast<int>(median * 1000));
  EXPECT_LT(median, 50.0);
}

TEST_F(LoopbackTest, SeventeenMebibyteBodyCrossesBothWays) {
  RequestClient client(participant_, RandomUuid());
  ASSERT_TRUE(client.WaitForService(kGenerous));
  ASSERT_TRUE(client.Call("echo", "warm-up", kGenerous, milliseconds(200)).has_value());

  const std::string body = test_support::PatternText(kMaxBodyBytes + (1u << 20));
  // One way, as when the daemon refuses an oversized request by its size.
  const auto one_way_start = Clock::now();
  const auto size = client.Call("size", body, seconds(60), seconds(30));
  const auto one_way = Clock::now() - one_way_start;
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->body, std::to_string(body.size()));

  const auto start = Clock::now();
  // A resend would queue another 17 MiB behind the first: wait well past the transfer time.
  const auto reply = client.Call("echo", body, seconds(60), seconds(30));
  const auto elapsed = Clock::now() - start;
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->body.size(), body.size());
  EXPECT_TRUE(reply->body == body);
  std::cout << "17 MiB request, small reply: " << Milliseconds(one_way)
            << " ms; 17 MiB request + 17 MiB reply: " << Milliseconds(elapsed) << " ms\n";
  EXPECT_LT(elapsed, seconds(20));
}

TEST_F(LoopbackTest, EachClientSeesOnlyItsOwnReplies) {
  Participant other_participant(domain_id_);
  RequestClient client_a(participant_, "client-a-" + RandomUuid());
  RequestClient client_b(other_participant, "client-b-" + RandomUuid());
  ASSERT_TRUE(client_a.WaitForService(kGenerous));
  ASSERT_TRUE(client_b.WaitForService(kGenerous));
  ASSERT_TRUE(client_a.Call("echo", "warm-up", kGenerous, milliseconds(200)).has_value());
  ASSERT_TRUE(client_b.Call("echo", "warm-up", kGenerous, milliseconds(200)).has_value());

  // A reply addressed to A with the id B is about to use must not reach B's reader.
  const std::string b_request_id = RandomUuid();
  ASSERT_TRUE(client_a.Call("forge", b_request_id, kGenerous).has_value());
  std::this_thread::sleep_for(milliseconds(200));  // let the forgery arrive, were it admitted
  const auto genuine = client_b.Call(b_request_id, "echo", "genuine", kGenerous);
  ASSERT_TRUE(genuine.has_value());
  EXPECT_EQ(genuine->body, "genuine");
  EXPECT_EQ(genuine->client_id, client_b.client_id());

  auto a = std::async(std::launch::async, test_support::FirstWrongEcho, std::ref(client_a), 100);
  auto b = std::async(std::launch::async, test_support::FirstWrongEcho, std::ref(client_b), 100);
  EXPECT_EQ(a.get(), -1);
  EXPECT_EQ(b.get(), -1);
}

TEST_F(LoopbackTest, LateSubscriberSeesTheLatestJobStateOfAnotherProcess) {
  RequestClient client(participant_, RandomUuid());
  ASSERT_TRUE(client.WaitForService(kGenerous));
  const std::string job_id = "job-" + RandomUuid();
  ASSERT_TRUE(client.Call("publish", job_id, kGenerous, milliseconds(200)).has_value());

  JobEventListener listener(participant_, job_id);
  const auto event = listener.WaitForEvent(kGenerous);
  ASSERT_TRUE(event.has_value());
  EXPECT_EQ(event->job_id, job_id);
  EXPECT_EQ(event->state, "done");
  EXPECT_EQ(event->progress, 1.0);
  EXPECT_FALSE(listener.WaitForEvent(milliseconds(500)).has_value());
}

}  // namespace
}  // namespace foid::transport
