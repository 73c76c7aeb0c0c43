#include "proto/request_client.h"

#include <algorithm>

#include <dds/dds.h>

#include "proto/dds_error.h"
#include "proto/filtered_reader.h"
#include "proto/qos.h"
#include "proto/uuid.h"
#include "proto/wait_set.h"
#include "proto/wire_codec.h"

namespace foid::transport {
namespace {

// Runs inside Cyclone when a reply reaches this client's reader (any thread): compares only.
bool IsReplyForClient(const void* sample, void* client_id) {
  const char* addressee = static_cast<const foid_wire_Reply*>(sample)->client_id;
  return addressee != nullptr && *static_cast<const std::string*>(client_id) == addressee;
}

// Writes `sample`. A write that flow control held up for the whole max_blocking_time
// (DDS_RETCODE_TIMEOUT) is left to the next resend; every other failure throws DdsError.
void WriteRequest(EntityHandle writer, const foid_wire_Request& sample) {
  const dds_return_t rc = dds_write(writer, &sample);
  if (rc != DDS_RETCODE_TIMEOUT) CheckDds(rc, "dds_write(foid_request)");
}

// The request topic and its writer; a control channel of a participant whose permissions deny
// it (DDS_RETCODE_NOT_ALLOWED_BY_SECURITY from the topic or the writer) stays empty.
struct RequestChannel {
  DdsEntity topic;
  DdsEntity writer;
};

RequestChannel OpenChannel(EntityHandle participant, const char* topic_name, bool may_be_denied) {
  RequestChannel channel;
  try {
    channel.topic = CreateTopic(participant, foid_wire_Request_desc, topic_name);
    const Qos qos =
        std::string(topic_name) == kControlTopic ? ControlWriterQos() : RequestWriterQos();
    channel.writer = DdsEntity(
        CheckDds(dds_create_writer(participant, channel.topic.get(), qos.get(), nullptr),
                 std::string("dds_create_writer(") + topic_name + ")"));
  } catch (const DdsError& error) {
    if (!may_be_denied || error.return_code() != DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) throw;
    return RequestChannel{};
  }
  CheckDds(dds_set_status_mask(channel.writer.get(), DDS_PUBLICATION_MATCHED_STATUS),
           std::string("dds_set_status_mask(") + topic_name + " writer)");
  return channel;
}

bool WriterMatched(EntityHandle writer) {
  dds_publication_matched_status_t status{};
  CheckDds(dds_get_publication_matched_status(writer, &status),
           "dds_get_publication_matched_status(foid_request)");
  return status.current_count > 0;
}

}  // namespace

struct RequestClient::Impl {
  Impl(EntityHandle participant, std::string id);

  // On the heap with the Impl, so the filter's pointer to it survives moves of the client.
  std::string client_id;
  RequestChannel requests;  // kRequestTopic: the reading methods
  RequestChannel control;   // kControlTopic: submit, cancel; empty if not permitted
  FilteredReader replies;  // only the replies addressed to client_id
  WaitSet match_waitset;   // the writer and reader themselves, on their matched statuses
};

RequestClient::Impl::Impl(EntityHandle participant, std::string id)
    : client_id(std::move(id)),
      requests(OpenChannel(participant, kRequestTopic, /*may_be_denied=*/false)),
      control(OpenChannel(participant, kControlTopic, /*may_be_denied=*/true)),
      replies(participant, foid_wire_Reply_desc, kReplyTopic, ReplyReaderQos().get(),
              IsReplyForClient, &client_id),
      match_waitset(participant) {
  CheckDds(dds_set_status_mask(replies.reader(), DDS_SUBSCRIPTION_MATCHED_STATUS),
           "dds_set_status_mask(foid_reply reader)");
  match_waitset.Attach(requests.writer.get());
  if (control.writer.get() != 0) match_waitset.Attach(control.writer.get());
  match_waitset.Attach(replies.reader());
}

RequestClient::RequestClient(const Participant& participant, std::string client_id)
    : impl_(std::make_unique<Impl>(participant.handle(), std::move(client_id))) {}

RequestClient::~RequestClient() = default;
RequestClient::RequestClient(RequestClient&&) noexcept = default;
RequestClient& RequestClient::operator=(RequestClient&&) noexcept = default;

const std::string& RequestClient::client_id() const { return impl_->client_id; }

bool RequestClient::WaitForService(std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = DeadlineAfter(timeout);
  for (;;) {
    // Reading a status resets its trigger, so the wait below sleeps until the next change.
    // A control writer that exists must be matched too, or a first submit would be lost.
    const bool control_matched =
        impl_->control.writer.get() == 0 || WriterMatched(impl_->control.writer.get());
    const bool requests_matched = WriterMatched(impl_->requests.writer.get());
    dds_subscription_matched_status_t reader_status{};
    CheckDds(dds_get_subscription_matched_status(impl_->replies.reader(), &reader_status),
             "dds_get_subscription_matched_status(foid_reply)");
    if (requests_matched && control_matched && reader_status.current_count > 0) return true;
    if (Clock::now() >= deadline) return false;
    impl_->match_waitset.WaitUntil(deadline);
  }
}

void RequestClient::CheckPermitted(const std::string& method) const {
  if (IsControlMethod(method) && impl_->control.writer.get() == 0)
    throw NotPermittedError(method + " is not permitted: this identity's DDS Security "
                            "permissions do not allow publishing on " + kControlTopic +
                            " (a viewer may only health, status, wait, result, list, query and campaign show)");
}

std::optional<ReplyMessage> RequestClient::Call(const std::string& method,
                                                const std::string& body,
                                                std::chrono::milliseconds timeout,
                                                std::chrono::milliseconds resend_interval) {
  return Call(RandomUuid(), method, body, timeout, resend_interval);
}

std::optional<ReplyMessage> RequestClient::Call(const std::string& request_id,
                                                const std::string& method,
                                                const std::string& body,
                                                std::chrono::milliseconds timeout,
                                                std::chrono::milliseconds resend_interval,
                                                const std::string& target) {
  std::optional<ReplyMessage> reply;
  Exchange(request_id, method, body, target, timeout, resend_interval,
           [&reply](ReplyMessage answer) {
             reply = std::move(answer);
             return true;
           }, [] { return false; });
  return reply;
}

std::map<std::string, ReplyMessage> RequestClient::CallEach(
    const std::string& request_id, const std::string& method, const std::string& body,
    std::chrono::milliseconds timeout, const std::function<std::vector<std::string>()>& expected,
    std::chrono::milliseconds resend_interval) {
  std::map<std::string, ReplyMessage> replies;
  const auto all_answered = [&] {
    for (const std::string& id : expected())
      if (!replies.count(id)) return false;
    return true;
  };
  Exchange(request_id, method, body, /*target=*/"", timeout, resend_interval,
           [&](ReplyMessage answer) {
             std::string daemon = answer.daemon;
             replies.emplace(std::move(daemon), std::move(answer));  // a resend's answer: kept first
             return all_answered();
           }, all_answered);
  return replies;
}

namespace {

// Bytes of body per resend_interval between two writes of one request. A resend only helps
// when the daemon never got the first write (it was not matched yet, or it restarted): a
// daemon that holds the request drops the copy. Every copy of a 16 MiB submit, though, costs
// the daemon's DDS receive thread its reassembly, during which no other request is delivered
// (bench/results.md "A large submit beside health"), so a large request is resent less often.
constexpr std::size_t kResendBytesPerInterval = 2u << 20;

std::chrono::milliseconds ResendStep(std::chrono::milliseconds resend_interval,
                                     std::size_t body_bytes) {
  const auto intervals = static_cast<long long>(1 + body_bytes / kResendBytesPerInterval);
  return std::max(resend_interval, std::chrono::milliseconds(1)) * intervals;
}

}  // namespace

void RequestClient::Exchange(const std::string& request_id, const std::string& method,
                             const std::string& body, const std::string& target,
                             std::chrono::milliseconds timeout,
                             std::chrono::milliseconds resend_interval,
                             const std::function<bool(ReplyMessage)>& on_reply,
                             const std::function<bool()>& done_without_reply) {
  CheckPermitted(method);
  const bool control = IsControlMethod(method);
  const EntityHandle writer = control ? impl_->control.writer.get() : impl_->requests.writer.get();
  const RequestMessage request{request_id, impl_->client_id, method, body, control, target};
  const foid_wire_Request sample = ToWire(request);
  const Clock::time_point deadline = DeadlineAfter(timeout);
  const auto resend_step = ResendStep(resend_interval, body.size());

  WriteRequest(writer, sample);
  Clock::time_point next_resend = DeadlineAfter(resend_step);
  bool done = false;
  for (;;) {
    TakeEach(impl_->replies.reader(), [&](const void* taken) {
      const auto& candidate = *static_cast<const foid_wire_Reply*>(taken);
      if (!done && candidate.request_id != nullptr && request_id == candidate.request_id)
        done = on_reply(FromWire(candidate));
    });
    if (done || done_without_reply()) return;
    const Clock::time_point now = Clock::now();
    if (now >= deadline) return;
    if (now >= next_resend) {
      WriteRequest(writer, sample);
      next_resend = DeadlineAfter(resend_step);
    }
    // Woken by a reply; the resend step also bounds how long a death goes unnoticed.
    impl_->replies.WaitForSamples(std::min(deadline, next_resend));
  }
}

}  // namespace foid::transport
