#include "proto/request_server.h"

#include <string>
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
  DdsEntity reply_writer;
  DdsEntity job_event_topic;
  DdsEntity job_event_writer;
  WaitSet waitset;
  DdsEntity request_condition;
  DdsEntity control_condition;
  DdsEntity wake_condition;
};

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
      reply_writer(CheckDds(
          dds_create_writer(participant, reply_topic.get(), ReplyWriterQos().get(), nullptr),
          "dds_create_writer(foid_reply)")),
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
    TakeEach(control ? impl_->control_reader.get() : impl_->request_reader.get(),
             [this, &requests, control](const void* sample) {
               RequestMessage request = FromWire(*static_cast<const foid_wire_Request*>(sample));
               if (!impl_->daemon_id.empty() && !request.target.empty() &&
                   request.target != impl_->daemon_id)
                 return;
               request.on_control_topic = control;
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
  CheckDds(dds_write(impl_->reply_writer.get(), &sample), "dds_write(foid_reply)");
}

void RequestServer::PublishJobEvent(const JobEventMessage& event) {
  const foid_wire_JobEvent sample = ToWire(event);
  CheckDds(dds_write(impl_->job_event_writer.get(), &sample), "dds_write(foid_job_event)");
}

}  // namespace foid::transport
