#include "proto/request_server.h"

#include <cstdio>
#include <string>
#include <unordered_map>
#include <utility>

#include <dds/dds.h>

#include "proto/dds_error.h"
#include "proto/qos.h"
#include "proto/wait_set.h"
#include "proto/wire_codec.h"

namespace foid::transport {

// Members are destroyed in reverse order: conditions before their readers, all before the
// waitset goes; the participant (not owned) outlives them all.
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
  WaitSet waitset;
  DdsEntity request_condition;
  DdsEntity control_condition;
  DdsEntity wake_condition;
  // The participant behind each writer seen (by publication handle). Cleared when it reaches
  // kCachedSenders, so that writers that come and go cannot grow it without bound.
  std::unordered_map<dds_instance_handle_t, std::string> senders;

  std::string SenderOf(EntityHandle reader, dds_instance_handle_t publication);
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
std::string RequestServer::Impl::SenderOf(EntityHandle reader, dds_instance_handle_t publication) {
  if (const auto known = senders.find(publication); known != senders.end()) return known->second;
  std::string name;
  if (dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader, publication)) {
    name = "participant " + HexGuid(endpoint->participant_key);
    dds_builtintopic_free_endpoint(endpoint);
  } else {
    name = "writer " + std::to_string(publication);  // gone already: its handle still tells it apart
  }
  if (senders.size() >= kCachedSenders) senders.clear();
  senders.emplace(publication, name);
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
      waitset(participant),
      request_condition(
          CheckDds(dds_create_readcondition(request_reader.get(), DDS_ANY_STATE),
                   "dds_create_readcondition(foid_request)")),
      control_condition(
          CheckDds(dds_create_readcondition(control_reader.get(), DDS_ANY_STATE),
                   "dds_create_readcondition(foid_control)")),
      wake_condition(
          CheckDds(dds_create_guardcondition(participant), "dds_create_guardcondition")) {
  waitset.Attach(request_condition.get());
  waitset.Attach(control_condition.get());
  waitset.Attach(wake_condition.get());
}

RequestServer::RequestServer(const Participant& participant, std::string daemon_id)
    : impl_(std::make_unique<Impl>(participant.handle(), std::move(daemon_id))) {}

RequestServer::~RequestServer() = default;
RequestServer::RequestServer(RequestServer&&) noexcept = default;
RequestServer& RequestServer::operator=(RequestServer&&) noexcept = default;

std::vector<RequestMessage> RequestServer::WaitForRequests(std::chrono::milliseconds timeout) {
  impl_->waitset.WaitUntil(DeadlineAfter(timeout));
  bool woken = false;
  CheckDds(dds_take_guardcondition(impl_->wake_condition.get(), &woken),
           "dds_take_guardcondition");
  std::vector<RequestMessage> requests;
  for (const bool control : {true, false}) {
    const EntityHandle reader = control ? impl_->control_reader.get() : impl_->request_reader.get();
    TakeEachWithInfo(reader, [this, &requests, control, reader](const void* sample,
                                                                 const dds_sample_info_t& info) {
      RequestMessage request = FromWire(*static_cast<const foid_wire_Request*>(sample));
      if (!impl_->daemon_id.empty() && !request.target.empty() &&
          request.target != impl_->daemon_id)
        return;
      request.on_control_topic = control;
      request.sender = impl_->SenderOf(reader, info.publication_handle);
      requests.push_back(std::move(request));
    });
  }
  return requests;
}

void RequestServer::Wake() {
  CheckDds(dds_set_guardcondition(impl_->wake_condition.get(), true), "dds_set_guardcondition");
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
