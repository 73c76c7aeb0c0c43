#include "proto/request_server.h"

#include <condition_variable>
#include <cstdio>
#include <exception>
#include <iterator>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <utility>

#include <dds/dds.h>

#include "proto/dds_error.h"
#include "proto/qos.h"
#include "proto/wait_set.h"
#include "proto/wire_codec.h"

namespace foid::transport {

namespace {

// The requests the intakes took, waiting for WaitForRequests. Bounded like a reader's own
// queue: an intake stops taking while it is full, and DDS then holds the rest.
struct Inbox {
  static constexpr std::size_t kMaxRequests = kMaxQueuedRequests;
  static constexpr std::size_t kMaxBytes = 4 * kMaxBodyBytes;

  std::mutex mutex;
  std::condition_variable arrived;  // requests, a Wake, or an intake's failure
  std::condition_variable drained;  // WaitForRequests took what was held
  std::vector<RequestMessage> requests;
  std::size_t bytes = 0;
  bool woken = false;
  std::exception_ptr failure;  // an intake's DDS error, rethrown by WaitForRequests

  bool Full() const { return requests.size() >= kMaxRequests || bytes >= kMaxBytes; }
};

// One reader's intake: a thread of its own takes the reader's samples as they arrive and
// copies them out of Cyclone. Copying a sample is what a large one costs its taker (a 16 MiB
// submit: its deserialization and the string copy, tenths of a second on a loaded machine,
// bench/results.md "A large submit beside health"), so it never holds up the request loop,
// nor the requests of the other topic (submit and cancel come on kControlTopic, all others
// on kRequestTopic).
class Intake {
 public:
  Intake(EntityHandle participant, EntityHandle reader, bool control,
         const std::string& daemon_id, Inbox& inbox)
      : reader_(reader),
        control_(control),
        daemon_id_(daemon_id),
        inbox_(inbox),
        waitset_(participant),
        condition_(CheckDds(dds_create_readcondition(reader, DDS_ANY_STATE),
                            "dds_create_readcondition(request intake)")),
        stop_condition_(
            CheckDds(dds_create_guardcondition(participant), "dds_create_guardcondition")) {
    waitset_.Attach(condition_.get());
    waitset_.Attach(stop_condition_.get());
    thread_ = std::thread([this] { Run(); });
  }

  ~Intake() {
    {
      std::lock_guard lock(inbox_.mutex);
      stopping_ = true;
    }
    inbox_.drained.notify_all();
    // If the guard cannot be set the intake still sees stopping_ within its wait's bound.
    dds_set_guardcondition(stop_condition_.get(), true);
    thread_.join();
  }
  Intake(const Intake&) = delete;
  Intake& operator=(const Intake&) = delete;

 private:
  // The longest an intake waits for DDS before it looks at stopping_ again.
  static constexpr std::chrono::milliseconds kStopCheck{500};

  void Run() {
    try {
      for (;;) {
        {
          std::unique_lock lock(inbox_.mutex);
          inbox_.drained.wait(lock, [this] { return stopping_ || !inbox_.Full(); });
          if (stopping_) return;
        }
        waitset_.WaitUntil(DeadlineAfter(kStopCheck));
        bool stop = false;
        CheckDds(dds_take_guardcondition(stop_condition_.get(), &stop), "dds_take_guardcondition");
        std::vector<RequestMessage> taken = Take();
        if (taken.empty()) continue;
        std::size_t bytes = 0;
        for (const RequestMessage& request : taken) bytes += request.body.size();
        {
          std::lock_guard lock(inbox_.mutex);
          inbox_.requests.insert(inbox_.requests.end(), std::make_move_iterator(taken.begin()),
                                 std::make_move_iterator(taken.end()));
          inbox_.bytes += bytes;
        }
        inbox_.arrived.notify_one();
      }
    } catch (...) {
      {
        std::lock_guard lock(inbox_.mutex);
        inbox_.failure = std::current_exception();
      }
      inbox_.arrived.notify_one();
    }
  }

  std::vector<RequestMessage> Take() {
    std::vector<RequestMessage> taken;
    TakeEachWithInfo(reader_, [this, &taken](const void* sample, const dds_sample_info_t& info) {
      RequestMessage request = FromWire(*static_cast<const foid_wire_Request*>(sample));
      if (!daemon_id_.empty() && !request.target.empty() && request.target != daemon_id_) return;
      request.on_control_topic = control_;
      request.sender = SenderOf(info.publication_handle);
      taken.push_back(std::move(request));
    });
    return taken;
  }

  std::string SenderOf(dds_instance_handle_t publication);

  EntityHandle reader_;
  bool control_;
  const std::string& daemon_id_;
  Inbox& inbox_;
  WaitSet waitset_;
  DdsEntity condition_;
  DdsEntity stop_condition_;
  bool stopping_ = false;  // guarded by inbox_.mutex
  // The participant behind each writer seen (by publication handle). Cleared when it reaches
  // kCachedSenders, so that writers that come and go cannot grow it without bound.
  std::unordered_map<dds_instance_handle_t, std::string> senders_;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace

// Members are destroyed in reverse order: the intakes (which stop their threads) before the
// readers they take from, all before the participant (not owned).
struct RequestServer::Impl {
  Impl(EntityHandle participant, std::string id);

  std::string daemon_id;
  DdsEntity request_topic;
  DdsEntity request_reader;
  DdsEntity control_topic;   // submit and cancel (kControlTopic)
  DdsEntity control_reader;
  DdsEntity reply_topic;
  DdsEntity reply_writer;        // replies of at most kSmallReplyBytes
  DdsEntity large_reply_writer;  // the others (proto/qos.h)
  DdsEntity job_event_topic;
  DdsEntity job_event_writer;
  Inbox inbox;
  std::unique_ptr<Intake> control_intake;
  std::unique_ptr<Intake> request_intake;
};

namespace {

constexpr std::size_t kCachedSenders = 4096;

std::string HexGuid(const dds_guid_t& guid) {
  std::string text;
  char digits[3];
  for (const unsigned char byte : guid.v) {
    std::snprintf(digits, sizeof digits, "%02x", byte);
    text += digits;
  }
  return text;
}

}  // namespace

// Cyclone's matched-publication data names the participant a writer belongs to: a program can
// choose its client_id freely, but not the GUID its participant was given at discovery (and
// with DDS Security that participant is authenticated).
std::string Intake::SenderOf(dds_instance_handle_t publication) {
  if (const auto known = senders_.find(publication); known != senders_.end()) return known->second;
  std::string name;
  if (dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader_, publication)) {
    name = "participant " + HexGuid(endpoint->participant_key);
    dds_builtintopic_free_endpoint(endpoint);
  } else {
    name = "writer " + std::to_string(publication);  // gone already: its handle still tells it apart
  }
  if (senders_.size() >= kCachedSenders) senders_.clear();
  senders_.emplace(publication, name);
  return name;
}

RequestServer::Impl::Impl(EntityHandle participant, std::string id)
    : daemon_id(std::move(id)),
      request_topic(CreateTopic(participant, foid_wire_Request_desc, kRequestTopic)),
      request_reader(CheckDds(
          dds_create_reader(participant, request_topic.get(), RequestReaderQos().get(), nullptr),
          "dds_create_reader(foid_request)")),
      control_topic(CreateTopic(participant, foid_wire_Request_desc, kControlTopic)),
      control_reader(CheckDds(
          dds_create_reader(participant, control_topic.get(), RequestReaderQos().get(), nullptr),
          "dds_create_reader(foid_control)")),
      reply_topic(CreateTopic(participant, foid_wire_Reply_desc, kReplyTopic)),
      reply_writer(CheckDds(dds_create_writer(participant, reply_topic.get(),
                                              ReplyWriterQos(kSmallReplyHistory).get(), nullptr),
                            "dds_create_writer(foid_reply)")),
      large_reply_writer(
          CheckDds(dds_create_writer(participant, reply_topic.get(),
                                     ReplyWriterQos(kLargeReplyHistory).get(), nullptr),
                   "dds_create_writer(foid_reply, large)")),
      job_event_topic(CreateTopic(participant, foid_wire_JobEvent_desc, kJobEventTopic)),
      job_event_writer(CheckDds(dds_create_writer(participant, job_event_topic.get(),
                                                  JobEventWriterQos().get(), nullptr),
                                "dds_create_writer(foid_job_event)")),
      control_intake(std::make_unique<Intake>(participant, control_reader.get(), /*control=*/true,
                                              daemon_id, inbox)),
      request_intake(std::make_unique<Intake>(participant, request_reader.get(),
                                              /*control=*/false, daemon_id, inbox)) {}

RequestServer::RequestServer(const Participant& participant, std::string daemon_id)
    : impl_(std::make_unique<Impl>(participant.handle(), std::move(daemon_id))) {}

RequestServer::~RequestServer() = default;
RequestServer::RequestServer(RequestServer&&) noexcept = default;
RequestServer& RequestServer::operator=(RequestServer&&) noexcept = default;

std::vector<RequestMessage> RequestServer::WaitForRequests(std::chrono::milliseconds timeout) {
  Inbox& inbox = impl_->inbox;
  std::vector<RequestMessage> requests;
  {
    std::unique_lock lock(inbox.mutex);
    inbox.arrived.wait_until(lock, DeadlineAfter(timeout), [&inbox] {
      return inbox.woken || inbox.failure || !inbox.requests.empty();
    });
    inbox.woken = false;
    if (inbox.failure) std::rethrow_exception(inbox.failure);
    requests.swap(inbox.requests);
    inbox.bytes = 0;
  }
  impl_->inbox.drained.notify_all();
  return requests;
}

void RequestServer::Wake() {
  {
    std::lock_guard lock(impl_->inbox.mutex);
    impl_->inbox.woken = true;
  }
  impl_->inbox.arrived.notify_one();
}

void RequestServer::SendReply(ReplyMessage reply) {
  reply.daemon = impl_->daemon_id;
  const foid_wire_Reply sample = ToWire(reply);
  const bool small = reply.body.size() + reply.error.size() <= kSmallReplyBytes;
  CheckDds(dds_write(small ? impl_->reply_writer.get() : impl_->large_reply_writer.get(), &sample),
           "dds_write(foid_reply)");
}

void RequestServer::PublishJobEvent(const JobEventMessage& event) {
  const foid_wire_JobEvent sample = ToWire(event);
  CheckDds(dds_write(impl_->job_event_writer.get(), &sample), "dds_write(foid_job_event)");
}

}  // namespace foid::transport
