#include "server/admission_queue.h"

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/wait_until.h"

namespace foid::server {
namespace {

using transport::ReplyMessage;
using transport::RequestMessage;
constexpr AdmissionQueue::Outcome kQueued = AdmissionQueue::Outcome::kQueued;
constexpr AdmissionQueue::Outcome kDuplicate = AdmissionQueue::Outcome::kDuplicate;
constexpr AdmissionQueue::Outcome kFull = AdmissionQueue::Outcome::kFull;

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
// The queue answers in microseconds: look often.
constexpr std::chrono::milliseconds kPoll(1);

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
    EXPECT_EQ(queue.Enqueue(Submit("a")), kQueued);
    EXPECT_EQ(queue.Enqueue(Submit("a")), kDuplicate);  // a resend while "a" is in admission
    EXPECT_EQ(queue.Enqueue(Submit("b")), kQueued);
    EXPECT_EQ(queue.Enqueue(Submit("b")), kDuplicate);  // a resend while "b" is queued
    EXPECT_EQ(queue.Enqueue(Submit("a", "another client")), kQueued);
    release.set_value();
    ASSERT_EQ(three_sent.get_future().wait_for(kDeadline), std::future_status::ready);
  }
  EXPECT_EQ(sent, (std::vector<std::string>{"a/c", "b/c", "a/another client"}));
}

TEST(AdmissionQueue, ARequestIdIsAdmittedAgainOnceAnswered) {
  std::atomic<int> replies{0};
  AdmissionQueue queue(Echo, [&](const ReplyMessage&) { ++replies; });
  ASSERT_EQ(queue.Enqueue(Submit("a")), kQueued);
  // The id leaves the in-flight set just after its reply is sent.
  const auto deadline = std::chrono::steady_clock::now() + kDeadline;
  EXPECT_TRUE(test_support::WaitUntil(deadline, [&] {
    return replies.load() == 1 && queue.Enqueue(Submit("a")) == kQueued;
  }, kPoll));
  EXPECT_TRUE(test_support::WaitUntil(deadline, [&] { return replies.load() >= 2; }, kPoll));
  EXPECT_EQ(replies.load(), 2);
}

// A flood of submits (any program on the domain may send one) fills the queue to its limits and
// no further: the rest are dropped unanswered, and a dropped one is taken again once the
// queue has room, as its client's resend would be.
TEST(AdmissionQueue, IsBoundedInSubmitsAndInBodyBytes) {
  std::promise<void> admitting;  // set once the first submit is in admission
  std::promise<void> release;    // holds that admission until the queue has been filled
  const std::shared_future<void> released = release.get_future().share();
  std::atomic<int> admitted{0};
  std::atomic<int> replies{0};
  std::promise<void> all_sent;
  {
    AdmissionQueue queue(
        [&](const RequestMessage& request) {
          if (admitted++ == 0) admitting.set_value();
          released.wait();
          return Echo(request);
        },
        [&](const ReplyMessage&) {
          if (++replies == 5) all_sent.set_value();
        },
        {.submits = 3, .body_bytes = 10});
    ASSERT_EQ(queue.Enqueue(Submit("held")), kQueued);
    ASSERT_EQ(admitting.get_future().wait_for(kDeadline), std::future_status::ready);
    // The queue itself is empty now. Bodies of 4 + 4 + 2 bytes fill it to both limits.
    RequestMessage b = Submit("b");
    b.body = "[1,2";
    RequestMessage c = Submit("c");
    c.body = "[3,4";
    EXPECT_EQ(queue.Enqueue(b), kQueued);
    EXPECT_EQ(queue.Enqueue(c), kQueued);
    EXPECT_EQ(queue.Enqueue(Submit("d")), kQueued);
    EXPECT_EQ(queue.Enqueue(Submit("e")), kFull);
    EXPECT_EQ(queue.Enqueue(Submit("b")), kDuplicate);
    release.set_value();
    // Once the queue drains, "e" is taken, as its client's resend would be.
    EXPECT_TRUE(test_support::WaitUntil(
        std::chrono::steady_clock::now() + kDeadline,
        [&] { return queue.Enqueue(Submit("e")) == kQueued; }, kPoll));
    ASSERT_EQ(all_sent.get_future().wait_for(kDeadline), std::future_status::ready);
  }
  EXPECT_EQ(replies.load(), 5);  // held, b, c, d, e
}

TEST(AdmissionQueue, RefusesABodyThatWouldPassTheByteLimit) {
  std::promise<void> release;
  const std::shared_future<void> released = release.get_future().share();
  AdmissionQueue queue(
      [&](const RequestMessage& request) {
        released.wait();
        return Echo(request);
      },
      [](const ReplyMessage&) {}, {.submits = 100, .body_bytes = 10});
  RequestMessage large = Submit("large");
  large.body = std::string(11, ' ');
  EXPECT_EQ(queue.Enqueue(large), kFull);
  large.body = std::string(10, ' ');
  EXPECT_EQ(queue.Enqueue(large), kQueued);
  release.set_value();
}

}  // namespace
}  // namespace foid::server
