#include "server/admission_queue.h"

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace foid::server {
namespace {

using transport::ReplyMessage;
using transport::RequestMessage;

RequestMessage Submit(const std::string& request_id, const std::string& client_id = "c") {
  return {request_id, client_id, "submit", "{}"};
}

ReplyMessage Echo(const RequestMessage& request) {
  ReplyMessage reply;
  reply.request_id = request.request_id;
  reply.client_id = request.client_id;
  return reply;
}

// A generous deadline against hangs, not a measurement.
constexpr std::chrono::seconds kDeadline(30);

TEST(AdmissionQueue, AdmitsEachRequestIdOnceAndSendsEveryReplyInOrder) {
  std::promise<void> release;  // holds the first admission until the resends are in
  const std::shared_future<void> released = release.get_future().share();
  std::mutex mutex;
  std::vector<std::string> sent;
  std::promise<void> three_sent;
  {
    AdmissionQueue queue(
        [&](const RequestMessage& request) {
          released.wait();
          return Echo(request);
        },
        [&](const ReplyMessage& reply) {
          std::lock_guard lock(mutex);
          sent.push_back(reply.request_id + "/" + reply.client_id);
          if (sent.size() == 3) three_sent.set_value();
        });
    EXPECT_TRUE(queue.Enqueue(Submit("a")));
    EXPECT_FALSE(queue.Enqueue(Submit("a")));  // a resend while "a" is in admission
    EXPECT_TRUE(queue.Enqueue(Submit("b")));
    EXPECT_FALSE(queue.Enqueue(Submit("b")));  // a resend while "b" is queued
    EXPECT_TRUE(queue.Enqueue(Submit("a", "another client")));
    release.set_value();
    ASSERT_EQ(three_sent.get_future().wait_for(kDeadline), std::future_status::ready);
  }
  EXPECT_EQ(sent, (std::vector<std::string>{"a/c", "b/c", "a/another client"}));
}

TEST(AdmissionQueue, ARequestIdIsAdmittedAgainOnceAnswered) {
  std::atomic<int> replies{0};
  AdmissionQueue queue(Echo, [&](const ReplyMessage&) { ++replies; });
  ASSERT_TRUE(queue.Enqueue(Submit("a")));
  // The id leaves the in-flight set just after its reply is sent.
  const auto deadline = std::chrono::steady_clock::now() + kDeadline;
  bool accepted = false;
  while (!accepted && std::chrono::steady_clock::now() < deadline) {
    accepted = replies.load() == 1 && queue.Enqueue(Submit("a"));
    if (!accepted) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(accepted);
  while (replies.load() < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(replies.load(), 2);
}

}  // namespace
}  // namespace foid::server
