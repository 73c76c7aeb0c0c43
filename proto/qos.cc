#include "proto/qos.h"

#include "proto/dds_error.h"

namespace foid::transport {
namespace {

Qos NewQos() {
  Qos qos(dds_create_qos());
  if (!qos) throw DdsError("dds_create_qos", DDS_RETCODE_OUT_OF_RESOURCES);
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, kMaxBlockingTime);
  return qos;
}

Qos RequestReplyQos(int32_t max_samples) {
  Qos qos = NewQos();
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_durability(qos.get(), DDS_DURABILITY_VOLATILE);
  dds_qset_resource_limits(qos.get(), max_samples, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return qos;
}

Qos RequestReplyWriterQos() {
  // Unlimited: a writer's unacknowledged data is bounded by Cyclone's flow control (the
  // writer history watermarks), which blocks a write for at most kMaxBlockingTime.
  Qos qos = RequestReplyQos(DDS_LENGTH_UNLIMITED);
  dds_qset_writer_data_lifecycle(qos.get(), false);
  return qos;
}

Qos JobEventQos(int32_t depth) {
  Qos qos = NewQos();
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, depth);
  dds_qset_durability(qos.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_resource_limits(qos.get(), DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, depth);
  return qos;
}

}  // namespace

Qos RequestWriterQos() { return RequestReplyWriterQos(); }

Qos ControlWriterQos() {
  Qos qos = RequestWriterQos();
  dds_qset_transport_priority(qos.get(), -1);
  return qos;
}
Qos RequestReaderQos() { return RequestReplyQos(kMaxQueuedRequests); }

Qos ReplyWriterQos(int32_t depth) {
  Qos qos = RequestReplyWriterQos();
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, depth);
  dds_qset_resource_limits(qos.get(), depth, DDS_LENGTH_UNLIMITED, depth);
  return qos;
}

Qos ReplyReaderQos() { return RequestReplyQos(kMaxQueuedReplies); }

Qos JobEventWriterQos() {
  Qos qos = JobEventQos(kJobEventHistory);
  // What a TRANSIENT_LOCAL writer keeps for late readers: the latest events of all jobs.
  dds_qset_durability_service(qos.get(), 0, DDS_HISTORY_KEEP_LAST, kJobEventHistory,
                              DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return qos;
}

// A listener's reader is filtered to its job before a sample is stored, so KEEP_LAST 1 keeps
// that job's latest event.
Qos JobEventReaderQos() { return JobEventQos(1); }

namespace {

Qos DaemonAnnouncementQos() {
  Qos qos = JobEventQos(1);  // reliable, TRANSIENT_LOCAL, KEEP_LAST 1 (per instance: per daemon)
  dds_qset_resource_limits(qos.get(), DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, 1);
  dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC, kDaemonLease);
  return qos;
}

}  // namespace

Qos DaemonAnnouncementWriterQos() {
  Qos qos = DaemonAnnouncementQos();
  // No autodispose: Cyclone 0.10.2 then reports a writer lost to liveliness as DISPOSED too,
  // and readers could not tell a death from a clean stop. DaemonAnnouncer::Withdraw disposes.
  dds_qset_writer_data_lifecycle(qos.get(), false);
  return qos;
}

Qos DaemonAnnouncementReaderQos() { return DaemonAnnouncementQos(); }

}  // namespace foid::transport
