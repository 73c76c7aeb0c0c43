#pragma once

#include <cstddef>
#include <memory>

#include <dds/dds.h>

// Internal to foid_transport: the explicit QoS of foid's three topics, in one place.
namespace foid::transport {

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using Qos = std::unique_ptr<dds_qos_t, QosDeleter>;

// The most samples a daemon's request reader holds before back-pressure on the clients
// (the daemon takes them at once; this only bounds memory if it stalls).
inline constexpr int32_t kMaxQueuedRequests = 4096;
// The most replies a client's reader holds (a client waits for one at a time).
inline constexpr int32_t kMaxQueuedReplies = 256;
// How long a reliable write may block for flow control before failing with a timeout.
inline constexpr dds_duration_t kMaxBlockingTime = DDS_SECS(1);

// Requests: reliable, KEEP_ALL, VOLATILE, on a keyless topic (proto/foid.idl).
Qos RequestWriterQos();
Qos RequestReaderQos();
// Submit and cancel (kControlTopic): a request's writer with transport priority -1, below
// Cyclone's Internal/SynchronousDeliveryPriorityThreshold (0 by default). The daemon's Cyclone
// then delivers them through its delivery queue's thread (dq.user) rather than on the receive
// thread, so reassembling and copying a 16 MiB submit there never holds up the health request
// that arrives behind it (bench/results.md "A large submit beside health").
Qos ControlWriterQos();

// Replies: reliable, VOLATILE, on a keyless topic, so every client's reader sees every reply
// (each keeps its own by client_id). A reliable writer keeps each reply until every matched
// reader has acknowledged it, and blocks its writes once more than WhcHigh bytes wait: with
// KEEP_ALL, one reader that stops acknowledging (a program that reads its replies slowly or
// never) would stall the replies of everyone. KEEP_LAST `depth` bounds what the writer keeps
// to its latest `depth` replies whoever reads them: a reply older than that is no longer
// repaired for a reader that missed it, whose client then resends (every second). The daemon
// writes small and large replies through writers of their own (proto/request_server.h), so
// that the bound is small in bytes for both.
Qos ReplyWriterQos(int32_t depth);
Qos ReplyReaderQos();

// Replies of at most kSmallReplyBytes (health, status, a query page: all but result pages)
// go through a writer that keeps the latest kSmallReplyHistory, at most 4 MiB; larger ones
// (result pages of up to 4 MiB) through one that keeps kLargeReplyHistory, at most 16 MiB.
// Both stay under the WhcHigh of foid's Cyclone configurations (64 MiB), so neither writer's
// flow control can be held by a reader that does not acknowledge.
inline constexpr std::size_t kSmallReplyBytes = std::size_t{64} << 10;
inline constexpr int32_t kSmallReplyHistory = 64;
inline constexpr int32_t kLargeReplyHistory = 4;

// How many of the latest job events (of all jobs) the daemon's writer keeps for listeners that
// join late: a few per job of the last ~100 jobs; older jobs' listeners learn their state from
// `status`. Bounded, whatever the number of jobs the daemon has run.
inline constexpr int32_t kJobEventHistory = 256;

// Job events: reliable, TRANSIENT_LOCAL on writer and reader, on the keyless JobEvent topic;
// the writer keeps the latest kJobEventHistory events, a listener's reader its job's latest.
Qos JobEventWriterQos();
Qos JobEventReaderQos();

// Daemon announcements: reliable, TRANSIENT_LOCAL, KEEP_LAST 1 per daemon id, AUTOMATIC
// liveliness with this lease: a daemon that dies without withdrawing (SIGKILL, a lost host) is
// NOT_ALIVE_NO_WRITERS on every reader within about this long. Cyclone asserts the liveliness
// of a participant's AUTOMATIC writers from its own lease thread, so a busy daemon stays alive.
inline constexpr dds_duration_t kDaemonLease = DDS_SECS(3);
// The writer does not autodispose: a clean stop disposes explicitly (DaemonAnnouncer::Withdraw),
// so readers tell a withdrawal (NOT_ALIVE_DISPOSED) from a death (NOT_ALIVE_NO_WRITERS).
Qos DaemonAnnouncementWriterQos();
Qos DaemonAnnouncementReaderQos();

}  // namespace foid::transport
