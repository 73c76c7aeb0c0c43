// The service across the loopback network: the TestService runs in a process of its own
// (proto_test_service), so every sample really travels over UDP on lo.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <functional>
#include <future>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "proto/job_event_listener.h"
#include "proto/request_client.h"
#include "proto/uuid.h"
#include "tests/proto/echo_calls.h"
#include "tests/proto/late_events.h"
#include "tests/proto/loopback_domain.h"
#include "tests/proto/test_service.h"
#include "tests/support/wait_until.h"

extern char** environ;

namespace foid::transport {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;

constexpr auto kGenerous = seconds(20);  // never reached when things work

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
    if (!foid::test_support::WaitUntil(Clock::now() + seconds(10),
                                       [&] { return waitpid(pid_, &status, WNOHANG) != 0; })) {
      ADD_FAILURE() << "proto_test_service did not stop when its input closed";
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
      return;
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

// Discovery, then 200 calls one after another, each answered with its own body. How long they
// take is measured by bench/run_service_bench.sh (foid's round trips beside ddsperf's), not here.
TEST_F(LoopbackTest, DiscoveryAndTwoHundredRoundTrips) {
  RequestClient client(participant_, RandomUuid());
  ASSERT_TRUE(client.WaitForService(kGenerous));
  // The first call also waits for the service to discover this client's reply reader.
  ASSERT_TRUE(client.Call("echo", "first", kGenerous, milliseconds(200)).has_value());
  for (int i = 0; i < 200; ++i) {
    const std::string body = R"({"call": )" + std::to_string(i) + "}";
    const auto reply = client.Call("echo", body, kGenerous);
    ASSERT_TRUE(reply.has_value()) << "call " << i;
    ASSERT_EQ(reply->body, body);
  }
}

TEST_F(LoopbackTest, SeventeenMebibyteBodyCrossesBothWays) {
  RequestClient client(participant_, RandomUuid());
  ASSERT_TRUE(client.WaitForService(kGenerous));
  ASSERT_TRUE(client.Call("echo", "warm-up", kGenerous, milliseconds(200)).has_value());

  const std::string body = test_support::PatternText(kMaxBodyBytes + (1u << 20));
  // One way, as when the daemon refuses an oversized request by its size.
  const auto size = client.Call("size", body, seconds(60), seconds(30));
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->body, std::to_string(body.size()));

  // A resend would queue another 17 MiB behind the first: wait well past the transfer time.
  const auto reply = client.Call("echo", body, seconds(60), seconds(30));
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->body.size(), body.size());
  EXPECT_TRUE(reply->body == body);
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
  // The service writes the forgery on its one reply writer before its answer to A, and before
  // its answer to B below; a reliable writer's samples reach each reader in order, so a forgery
  // that B's reader admitted would be taken before the genuine reply.
  ASSERT_TRUE(client_a.Call("forge", b_request_id, kGenerous).has_value());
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
  const auto seen = test_support::EventsUntilState(listener, "done", kGenerous, 3);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back().job_id, job_id);
  EXPECT_EQ(seen.back().state, "done");
  EXPECT_EQ(seen.back().progress, 1.0);
  EXPECT_TRUE(test_support::InPublicationOrder(seen, {"queued", "running", "done"}));
  EXPECT_FALSE(listener.WaitForEvent(milliseconds(500)).has_value());
}

}  // namespace
}  // namespace foid::transport
