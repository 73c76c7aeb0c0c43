#include "proto/wire_codec.h"

#include <stdexcept>
#include <string>

#include "proto/dds_error.h"

namespace foid::transport {
namespace {

// dds_write only reads the strings; the const_cast is for the generated struct's char*.
char* WireString(const std::string& value, const char* field) {
  if (const auto nul = value.find('\0'); nul != std::string::npos) {
    throw std::invalid_argument(std::string(field) + ": must not contain a NUL byte (found at " +
                                std::to_string(nul) + " of " + std::to_string(value.size()) +
                                " bytes)");
  }
  return const_cast<char*>(value.c_str());
}

std::string FromWireString(const char* value) { return value != nullptr ? value : ""; }

}  // namespace

foid_wire_Request ToWire(const RequestMessage& message) {
  return {WireString(message.request_id, "request.request_id"),
          WireString(message.client_id, "request.client_id"),
          WireString(message.method, "request.method"),
          WireString(message.body, "request.body"),
          WireString(message.target, "request.target")};
}

foid_wire_Reply ToWire(const ReplyMessage& message) {
  return {WireString(message.request_id, "reply.request_id"),
          WireString(message.client_id, "reply.client_id"),
          static_cast<int32_t>(message.status), WireString(message.error, "reply.error"),
          WireString(message.body, "reply.body"), WireString(message.daemon, "reply.daemon")};
}

foid_wire_JobEvent ToWire(const JobEventMessage& message) {
  return {WireString(message.job_id, "job_event.job_id"),
          WireString(message.state, "job_event.state"), message.progress,
          WireString(message.message, "job_event.message")};
}

RequestMessage FromWire(const foid_wire_Request& sample) {
  return {FromWireString(sample.request_id), FromWireString(sample.client_id),
          FromWireString(sample.method), FromWireString(sample.body),
          /*on_control_topic=*/false, FromWireString(sample.target)};
}

ReplyMessage FromWire(const foid_wire_Reply& sample) {
  // Every int32 is a valid ReplyStatus (fixed underlying type); ToString names unknown ones.
  return {FromWireString(sample.request_id), FromWireString(sample.client_id),
          static_cast<ReplyStatus>(sample.status), FromWireString(sample.error),
          FromWireString(sample.body), FromWireString(sample.daemon)};
}

JobEventMessage FromWire(const foid_wire_JobEvent& sample) {
  return {FromWireString(sample.job_id), FromWireString(sample.state), sample.progress,
          FromWireString(sample.message)};
}

DdsEntity CreateTopic(EntityHandle participant, const dds_topic_descriptor_t& descriptor,
                      const char* name) {
  return DdsEntity(CheckDds(dds_create_topic(participant, &descriptor, name, nullptr, nullptr),
                            std::string("dds_create_topic(") + name + ")"));
}

void TakeEach(EntityHandle reader, const std::function<void(const void* sample)>& on_sample) {
  TakeEachWithInfo(reader, [&on_sample](const void* sample, const dds_sample_info_t&) {
    on_sample(sample);
  });
}

void TakeEachWithInfo(
    EntityHandle reader,
    const std::function<void(const void* sample, const dds_sample_info_t& info)>& on_sample) {
  constexpr int32_t kBatch = 16;
  for (;;) {
    void* samples[kBatch] = {};  // samples[0] == nullptr: Cyclone lends the buffer
    dds_sample_info_t infos[kBatch];
    const int32_t taken = CheckDds(dds_take(reader, samples, infos, kBatch, kBatch), "dds_take");
    if (taken == 0) return;  // nothing lent when nothing is taken
    try {
      for (int32_t i = 0; i < taken; ++i) {
        if (infos[i].valid_data) on_sample(samples[i], infos[i]);
      }
    } catch (...) {
      (void)dds_return_loan(reader, samples, taken);
      throw;
    }
    CheckDds(dds_return_loan(reader, samples, taken), "dds_return_loan");
    if (taken < kBatch) return;
  }
}


foid_wire_DaemonAnnouncement ToWire(const DaemonAnnouncementMessage& message,
                                    std::vector<char*>& peer_views) {
  peer_views.clear();
  for (const std::string& peer : message.peers) peer_views.push_back(WireString(peer, "daemon.peers"));
  const dds_sequence_string peers{static_cast<uint32_t>(peer_views.size()),
                                  static_cast<uint32_t>(peer_views.size()),
                                  peer_views.empty() ? nullptr : peer_views.data(),
                                  /*_release=*/false};
  return {WireString(message.id, "daemon.id"), WireString(message.host, "daemon.host"),
          message.workers, message.queue_length, message.running,
          WireString(message.version, "daemon.version"), message.started, peers};
}

DaemonAnnouncementMessage FromWire(const foid_wire_DaemonAnnouncement& sample) {
  DaemonAnnouncementMessage message{FromWireString(sample.id), FromWireString(sample.host),
                                    sample.workers, sample.queue_length, sample.running,
                                    FromWireString(sample.version), sample.started};
  // Bounded before copying: any program on the domain may write this topic.
  if (sample.peers._length <= kMaxAnnouncedPeers && sample.peers._buffer != nullptr) {
    message.peers.reserve(sample.peers._length);
    for (uint32_t i = 0; i < sample.peers._length; ++i)
      message.peers.push_back(FromWireString(sample.peers._buffer[i]));
  }
  return message;
}

}  // namespace foid::transport
