// RequestServer and RequestClient in one process (each on its own participant). The same
// service across the loopback network is in loopback_test.cc.
#include <unistd.h>

#include <chrono>
#include <functional>
#include <future>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "proto/request_client.h"
#include "proto/request_server.h"
#include "proto/uuid.h"
#include "tests/proto/echo_calls.h"
#include "tests/proto/loopback_domain.h"
#include "tests/proto/test_service.h"
#include "tests/support/process_state.h"
#include "tests/support/wait_until.h"

namespace foid::transport {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;

constexpr auto kGenerous = seconds(10);  // never reached when things work
constexpr auto kAges = std::chrono::hours(1);  // a timeout no test run reaches

// No test here bounds how long something takes from above: that would measure the machine.
// The lower bounds that remain check that a call which reports its timeout (or resends after
// its interval) let that time pass first, which no slow machine can break. A hang is caught
// by each wait's own generous timeout and by CTest's.

class RequestReplyTest : public ::testing::Test {
 protected:
  const std::uint32_t domain_id_ = test_support::UseLoopbackDomain();
  Participant participant_{domain_id_};
};

TEST_F(RequestReplyTest, CallRoundTripEchoesTheBody) {
  test_support::ServiceThread service(domain_id_);
  RequestClient client(participant_, RandomUuid());
  ASSERT_TRUE(client.WaitForService(kGenerous));

  const std::optional<ReplyMessage> reply = client.Call("echo", R"({"kind": "design"})", kGenerous);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->client_id, client.client_id());
  EXPECT_EQ(reply->status, ReplyStatus::kOk);
  EXPECT_EQ(reply->error, "");
  EXPECT_EQ(reply->body, R"({"kind": "design"})");
  EXPECT_EQ(reply->request_id.size(), 36u);  // a fresh UUID
}

TEST_F(RequestReplyTest, EmptyStringsStatusAndErrorTravel) {
  test_support::ServiceThread service(domain_id_);
  RequestClient client(participant_, RandomUuid());
  ASSERT_TRUE(client.WaitForService(kGenerous));

  const auto empty = client.Call("echo", "", kGenerous);
  ASSERT_TRUE(empty.has_value());
  EXPECT_EQ(empty->body, "");

  const auto not_found = client.Call("not-found", "{}", kGenerous);
  ASSERT_TRUE(not_found.has_value());
  EXPECT_EQ(not_found->status, ReplyStatus::kNotFound);
  EXPECT_EQ(not_found->error, "job: unknown");
  EXPECT_EQ(not_found->body, "");
}

TEST_F(RequestReplyTest, ConsecutiveCallsGetTheirOwnReplies) {
  test_support::ServiceThread service(domain_id_);
  RequestClient client(participant_, RandomUuid());
  ASSERT_TRUE(client.WaitForService(kGenerous));
  for (int i = 0; i < 50; ++i) {
    const auto reply = client.Call("echo", "call " + std::to_string(i), kGenerous);
    ASSERT_TRUE(reply.has_value());
    EXPECT_EQ(reply->body, "call " + std::to_string(i));
  }
}

// Two clients calling at once each get only their own replies.
TEST_F(RequestReplyTest, TwoClientsAtOnceEachGetTheirOwnReplies) {
  test_support::ServiceThread service(domain_id_);
  Participant other_participant(domain_id_);
  RequestClient client_a(participant_, "client-a-" + RandomUuid());
  RequestClient client_b(other_participant, "client-b-" + RandomUuid());
  ASSERT_TRUE(client_a.WaitForService(kGenerous));
  ASSERT_TRUE(client_b.WaitForService(kGenerous));

  auto a = std::async(std::launch::async, test_support::FirstWrongEcho, std::ref(client_a), 100);
  auto b = std::async(std::launch::async, test_support::FirstWrongEcho, std::ref(client_b), 100);
  EXPECT_EQ(a.get(), -1);
  EXPECT_EQ(b.get(), -1);
}

// The filter, not just request-id matching, keeps another client's replies out: client A has
// the service write a reply addressed to A but carrying the request id that B then uses. B's
// reader never admits it, so B's call returns B's genuine reply rather than the forgery.
TEST_F(RequestReplyTest, ClientNeverSeesRepliesAddressedToAnotherClient) {
  test_support::ServiceThread service(domain_id_);
  RequestClient client_a(participant_, "client-a-" + RandomUuid());
  RequestClient client_b(participant_, "client-b-" + RandomUuid());
  ASSERT_TRUE(client_a.WaitForService(kGenerous));
  ASSERT_TRUE(client_b.WaitForService(kGenerous));

  const std::string b_request_id = RandomUuid();
  const auto forge = client_a.Call("forge", b_request_id, kGenerous);
  ASSERT_TRUE(forge.has_value());
  EXPECT_EQ(forge->body, "forged-for:" + b_request_id);

  const auto reply = client_b.Call(b_request_id, "echo", "genuine", kGenerous);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->body, "genuine");
  EXPECT_EQ(reply->client_id, client_b.client_id());
  EXPECT_EQ(reply->request_id, b_request_id);
}

// The service drops the first delivery of every request id: the call only succeeds because it
// writes the same request (same id) again after resend_interval.
TEST_F(RequestReplyTest, ResendKeepsTheRequestId) {
  test_support::ServiceThread service(domain_id_);
  RequestClient client(participant_, RandomUuid());
  ASSERT_TRUE(client.WaitForService(kGenerous));

  const std::string request_id = RandomUuid();
  const auto reply = client.Call(request_id, "ignore-first", "", kGenerous, milliseconds(200));
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->request_id, request_id);
  EXPECT_EQ(reply->body, "delivery 2");  // only a resend of the same id gets a reply

  // A later call with the same id is one more delivery of the same request to the service.
  const auto again = client.Call(request_id, "ignore-first", "", kGenerous, milliseconds(200));
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->body, "delivery 3");
}

TEST_F(RequestReplyTest, CallWithoutServerTimesOut) {
  RequestClient client(participant_, RandomUuid());
  const auto reply = client.Call("echo", "anyone?", milliseconds(500), milliseconds(100));
  EXPECT_FALSE(reply.has_value());
}

TEST_F(RequestReplyTest, WaitForServiceFalseWithoutServerTrueWithOne) {
  RequestClient client(participant_, RandomUuid());
  EXPECT_FALSE(client.WaitForService(milliseconds(300)));

  test_support::ServiceThread service(domain_id_);
  EXPECT_TRUE(client.WaitForService(kGenerous));
}

// A wait that is woken returns before its timeout. The waits below have a timeout (kAges)
// that no test run reaches, so returning at all within kGenerous proves the wake: kGenerous
// is a hang guard, not a measure of promptness.
TEST_F(RequestReplyTest, WakeUnblocksWaitForRequests) {
  RequestServer server(participant_);
  std::promise<pid_t> waiter;
  auto waiting = std::async(std::launch::async, [&server, &waiter] {
    waiter.set_value(gettid());
    return server.WaitForRequests(kAges).size();
  });
  // Woken while it waits, not kept for later: the waiter's thread is asleep in the wait first
  // (nothing else on its way in blocks).
  const pid_t tid = waiter.get_future().get();
  EXPECT_TRUE(foid::test_support::WaitUntil(
      Clock::now() + kGenerous, [tid] { return foid::test_support::ThreadState(tid) == 'S'; },
      milliseconds(1)));
  server.Wake();
  ASSERT_EQ(waiting.wait_for(kGenerous), std::future_status::ready);
  EXPECT_EQ(waiting.get(), 0u);

  // A Wake with no one waiting is kept for the next wait, which returns without waiting for its
  // timeout; then the guard is reset and a wait runs to its timeout.
  server.Wake();
  auto kept = std::async(std::launch::async, [&server] {
    return server.WaitForRequests(kAges).size();
  });
  ASSERT_EQ(kept.wait_for(kGenerous), std::future_status::ready);
  EXPECT_EQ(kept.get(), 0u);
  EXPECT_TRUE(server.WaitForRequests(milliseconds(200)).empty());  // the guard was reset
}

TEST_F(RequestReplyTest, SeventeenMebibyteBodiesGoBothWays) {
  test_support::ServiceThread service(domain_id_);
  RequestClient client(participant_, RandomUuid());
  ASSERT_TRUE(client.WaitForService(kGenerous));
  const std::string body = test_support::PatternText(kMaxBodyBytes + (1u << 20));
  const auto reply = client.Call("echo", body, seconds(30));
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->body.size(), body.size());
  EXPECT_TRUE(reply->body == body);
}

TEST_F(RequestReplyTest, RefusesStringsWithNulBytes) {
  RequestClient client(participant_, RandomUuid());
  const std::string body("{\"a\":\0}", 7);
  try {
    client.Call("echo", body, milliseconds(100));
    FAIL() << "a body with a NUL byte was sent";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("request.body"), std::string::npos) << error.what();
  }
}

TEST_F(RequestReplyTest, ObjectsMoveWithoutLosingTheirFilter) {
  test_support::ServiceThread service(domain_id_);
  RequestClient original(participant_, RandomUuid());
  const std::string id = original.client_id();
  RequestClient moved = std::move(original);
  ASSERT_TRUE(moved.WaitForService(kGenerous));
  const auto reply = moved.Call("echo", "after move", kGenerous);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->client_id, id);
  EXPECT_EQ(reply->body, "after move");
}

}  // namespace
}  // namespace foid::transport
