// Which of foidd's methods RequestHandlers answers on the request front and which it hands to
// its admission thread: campaign_start and campaign_add parse and commit documents of up to
// 16 MiB, so, as submit, they must come back from Handle unanswered (queued) and be answered
// through send_later, while health is answered in Handle even with the admission thread held.
// A real store file, the real scheduler and foid-worker run the campaign's step-0 job; no DDS.

#include <chrono>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <future>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/job/job_result.h"
#include "server/request_handlers.h"
#include "server/scheduler.h"
#include "server/store/job_state.h"
#include "server/store/job_store.h"
#include "tests/support/temp_directory.h"
#include "tests/support/wait_until.h"

namespace foid::server {
namespace {

using nlohmann::json;
using transport::ReplyMessage;
using transport::ReplyStatus;
using transport::RequestMessage;

// A generous deadline against hangs, not a measurement.
constexpr std::chrono::seconds kDeadline(60);

// The replies sent through send_later, in order. While held, a send waits for Release: the
// admission thread is then busy, as it is while it parses a 16 MiB record.
class Mailbox {
 public:
  void Send(const ReplyMessage& reply) {
    std::unique_lock lock(mutex_);
    if (held_) {
      ++waiting_;
      changed_.notify_all();
      changed_.wait(lock, [this] { return !held_; });
      --waiting_;
    }
    replies_.push_back(reply);
    changed_.notify_all();
  }
  void Hold() {
    std::lock_guard lock(mutex_);
    held_ = true;
  }
  // Whether a send is waiting in Hold (the admission thread is held), by the deadline.
  bool WaitForHeldSend() {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, kDeadline, [this] { return waiting_ > 0; });
  }
  void Release() {
    {
      std::lock_guard lock(mutex_);
      held_ = false;
    }
    changed_.notify_all();
  }
  // The next reply sent, or nullopt if none comes by the deadline.
  std::optional<ReplyMessage> Next() {
    std::unique_lock lock(mutex_);
    if (!changed_.wait_for(lock, kDeadline, [this] { return !replies_.empty(); }))
      return std::nullopt;
    ReplyMessage reply = std::move(replies_.front());
    replies_.pop_front();
    return reply;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<ReplyMessage> replies_;
  bool held_ = false;
  int waiting_ = 0;
};

std::string ReadText(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

RequestMessage Request(const std::string& request_id, const std::string& method,
                       const std::string& body) {
  RequestMessage request{request_id, "test-client", method, body};
  request.on_control_topic = transport::IsControlMethod(method);
  return request;
}

json Body(const ReplyMessage& reply) { return json::parse(reply.body); }

class RequestHandlersAdmission : public ::testing::Test {
 protected:
  // A failed assertion may leave the admission thread held; ~RequestHandlers joins it.
  ~RequestHandlersAdmission() override { mailbox_.Release(); }

  test_support::TempDirectory folder_{"foid-handlers"};
  std::string database_ = folder_.File("foid.sqlite");
  store::JobStore store_ = store::JobStore::Open(database_);
  Scheduler scheduler_{database_,
                       SchedulerOptions{.pool = WorkerPoolOptions{1, FOID_WORKER, 0}},
                       [](const transport::JobEventMessage&) {}};
  Mailbox mailbox_;
  RequestHandlers handlers_{store_,
                            scheduler_,
                            AdmissionPolicy{},
                            DaemonIdentity{"test-daemon", database_, "test-host", 0, 0},
                            [](const transport::JobEventMessage&) {},
                            [this](const ReplyMessage& reply) { mailbox_.Send(reply); }};
};

TEST_F(RequestHandlersAdmission, CampaignStartAndAddAreAnsweredFromTheAdmissionThread) {
  scheduler_.Start();
  const std::string spec = ReadText(std::string(FOID_EXAMPLES) + "/campaign_rig.json");
  const RequestMessage start = Request("start-1", "campaign_start", spec);
  ASSERT_FALSE(handlers_.Handle(start).has_value()) << "campaign_start ran on the request front";
  const std::optional<ReplyMessage> started = mailbox_.Next();
  ASSERT_TRUE(started.has_value());
  ASSERT_EQ(started->status, ReplyStatus::kOk) << started->body;
  EXPECT_EQ(started->request_id, "start-1");
  const std::string campaign = Body(*started)["campaign"].get<std::string>();
  EXPECT_EQ(Body(*started)["duplicate"], false);

  // A resend of a stored start is answered at once from the store, as a submit's is.
  const std::optional<ReplyMessage> resent = handlers_.Handle(start);
  ASSERT_TRUE(resent.has_value()) << "a stored campaign_start's resend was queued";
  EXPECT_EQ(Body(*resent)["campaign"], campaign);
  EXPECT_EQ(Body(*resent)["duplicate"], true);

  // The worker designs round 1; its signal is what the rig plays.
  ASSERT_TRUE(test_support::WaitUntil(std::chrono::steady_clock::now() + kDeadline, [&] {
    const std::optional<store::JobRecord> job = store_.jobs().FindStatus(campaign);
    return job && store::IsTerminal(job->state);
  }));
  const std::optional<store::JobRecord> step0 = store_.jobs().Find(campaign);
  ASSERT_EQ(step0->state, store::JobState::kDone) << step0->error_json;
  const JobResult designed = JobResultFromJson(json::parse(step0->result_json));
  const std::vector<double> u = *std::get<CampaignResult>(*designed.result).next->signal.u;
  std::vector<double> y;
  double output = 0.0;
  for (const double input : u) y.push_back(output = 0.9 * output + 0.1 * input);
  const RequestMessage add = Request(
      "add-1", "campaign_add", json{{"campaign", campaign}, {"data", {{"u", u}, {"y", y}}}}.dump());

  // The admission thread held in its next send: the add waits behind it, health does not.
  mailbox_.Hold();
  ASSERT_FALSE(handlers_.Handle(add).has_value()) << "campaign_add ran on the request front";
  ASSERT_TRUE(mailbox_.WaitForHeldSend());
  const std::optional<ReplyMessage> health = handlers_.Handle(Request("health-1", "health", "{}"));
  ASSERT_TRUE(health.has_value());
  EXPECT_EQ(health->status, ReplyStatus::kOk);
  // A resend while the add is in admission is dropped: its original's reply answers it.
  EXPECT_FALSE(handlers_.Handle(add).has_value());
  // A viewer's add (on the request topic) is refused at once, before any queue.
  RequestMessage viewer_add = add;
  viewer_add.request_id = "add-by-viewer";
  viewer_add.on_control_topic = false;
  const std::optional<ReplyMessage> refused = handlers_.Handle(viewer_add);
  ASSERT_TRUE(refused.has_value());
  EXPECT_EQ(refused->status, ReplyStatus::kNotPermitted);
  // Behind the add and its dropped resend: an add for a campaign that does not exist.
  const RequestMessage unknown =
      Request("add-unknown", "campaign_add",
              json{{"campaign", "0123456789abcdef"}, {"data", json::object()}}.dump());
  EXPECT_FALSE(handlers_.Handle(unknown).has_value());
  mailbox_.Release();

  const std::optional<ReplyMessage> added = mailbox_.Next();
  ASSERT_TRUE(added.has_value());
  ASSERT_EQ(added->status, ReplyStatus::kOk) << added->body;
  EXPECT_EQ(added->request_id, "add-1");
  EXPECT_EQ(Body(*added)["campaign"], campaign);
  EXPECT_EQ(Body(*added)["round"], 2);
  EXPECT_EQ(Body(*added)["duplicate"], false);
  // Next comes the unknown campaign's reply, not a second one to add-1: the resend was dropped.
  const std::optional<ReplyMessage> not_found = mailbox_.Next();
  ASSERT_TRUE(not_found.has_value());
  EXPECT_EQ(not_found->request_id, "add-unknown");
  EXPECT_EQ(not_found->status, ReplyStatus::kNotFound);

  // A resend of the stored add goes through the admission thread too (its reply names the
  // campaign its body names) and gets the same step.
  EXPECT_FALSE(handlers_.Handle(add).has_value());
  const std::optional<ReplyMessage> added_again = mailbox_.Next();
  ASSERT_TRUE(added_again.has_value());
  EXPECT_EQ(added_again->request_id, "add-1");
  EXPECT_EQ(Body(*added_again)["job"], Body(*added)["job"]);
  EXPECT_EQ(Body(*added_again)["duplicate"], true);

  // campaign_show stays on the request front: two steps now.
  const std::optional<ReplyMessage> shown =
      handlers_.Handle(Request("show-1", "campaign_show", json{{"campaign", campaign}}.dump()));
  ASSERT_TRUE(shown.has_value());
  EXPECT_EQ(Body(*shown)["steps"].size(), 2u);
}

}  // namespace
}  // namespace foid::server
