#include "proto/daemon_presence.h"

#include <algorithm>
#include <set>
#include <string_view>
#include <thread>

#include <dds/dds.h>

#include "proto/dds_error.h"
#include "proto/qos.h"
#include "proto/wait_set.h"
#include "proto/wire_codec.h"

namespace foid::transport {

struct DaemonAnnouncer::Impl {
  DdsEntity topic;
  DdsEntity writer;
  std::string last_id;  // the id of the last Publish: the instance to withdraw
};

DaemonAnnouncer::DaemonAnnouncer(const Participant& participant)
    : impl_(std::make_unique<Impl>()) {
  impl_->topic = CreateTopic(participant.handle(), foid_wire_DaemonAnnouncement_desc, kDaemonTopic);
  impl_->writer = DdsEntity(CheckDds(dds_create_writer(participant.handle(), impl_->topic.get(),
                                                       DaemonAnnouncementWriterQos().get(), nullptr),
                                     "dds_create_writer(foid_daemon)"));
}

DaemonAnnouncer::~DaemonAnnouncer() {
  // Deleting the writer only unregisters (no autodispose, proto/qos.cc): dispose first.
  if (impl_) {
    try {
      Withdraw();
    } catch (const std::exception&) {
      // The writer's deletion below unregisters its instance all the same (then readers see
      // NOT_ALIVE_NO_WRITERS, as after a death).
    }
  }
}
DaemonAnnouncer::DaemonAnnouncer(DaemonAnnouncer&&) noexcept = default;
DaemonAnnouncer& DaemonAnnouncer::operator=(DaemonAnnouncer&&) noexcept = default;

void DaemonAnnouncer::Publish(const DaemonAnnouncementMessage& announcement) {
  std::vector<char*> peer_views;
  const foid_wire_DaemonAnnouncement sample = ToWire(announcement, peer_views);
  CheckDds(dds_write(impl_->writer.get(), &sample), "dds_write(foid_daemon)");
  impl_->last_id = announcement.id;
}

void DaemonAnnouncer::Withdraw() {
  if (impl_->last_id.empty()) return;
  DaemonAnnouncementMessage key;
  key.id = impl_->last_id;
  std::vector<char*> peer_views;
  const foid_wire_DaemonAnnouncement sample = ToWire(key, peer_views);
  CheckDds(dds_dispose(impl_->writer.get(), &sample), "dds_dispose(foid_daemon)");
  CheckDds(dds_unregister_instance(impl_->writer.get(), &sample),
           "dds_unregister_instance(foid_daemon)");
  impl_->last_id.clear();
}

struct DaemonDirectory::Impl {
  DdsEntity topic;
  DdsEntity reader;
};

DaemonDirectory::DaemonDirectory(const Participant& participant) : impl_(std::make_unique<Impl>()) {
  impl_->topic = CreateTopic(participant.handle(), foid_wire_DaemonAnnouncement_desc, kDaemonTopic);
  impl_->reader = DdsEntity(CheckDds(dds_create_reader(participant.handle(), impl_->topic.get(),
                                                       DaemonAnnouncementReaderQos().get(), nullptr),
                                     "dds_create_reader(foid_daemon)"));
}

DaemonDirectory::~DaemonDirectory() = default;
DaemonDirectory::DaemonDirectory(DaemonDirectory&&) noexcept = default;
DaemonDirectory& DaemonDirectory::operator=(DaemonDirectory&&) noexcept = default;

std::vector<DaemonEntry> DaemonDirectory::Entries() const {
  // Read, not take: the reader keeps each daemon's latest sample (KEEP_LAST 1 per instance)
  // and its instance state, which is the directory.
  constexpr int32_t kMaxDaemons = 1024;
  std::vector<void*> samples(kMaxDaemons, nullptr);  // samples[0] == nullptr: a loan
  std::vector<dds_sample_info_t> infos(kMaxDaemons);
  const int32_t read = CheckDds(
      dds_read(impl_->reader.get(), samples.data(), infos.data(), kMaxDaemons, kMaxDaemons),
      "dds_read(foid_daemon)");
  std::vector<DaemonEntry> entries;
  for (int32_t i = 0; i < read; ++i) {
    if (!infos[i].valid_data) continue;  // a dispose or unregister notice: its key only
    entries.push_back(
        {FromWire(*static_cast<const foid_wire_DaemonAnnouncement*>(samples[i])),
         infos[i].instance_state == DDS_IST_ALIVE,
         infos[i].instance_state == DDS_IST_NOT_ALIVE_DISPOSED});
  }
  if (read > 0) CheckDds(dds_return_loan(impl_->reader.get(), samples.data(), read),
                         "dds_return_loan(foid_daemon)");
  std::sort(entries.begin(), entries.end(), [](const DaemonEntry& a, const DaemonEntry& b) {
    return a.announcement.id < b.announcement.id;
  });
  return entries;
}

std::vector<DaemonAnnouncementMessage> DaemonDirectory::Live() const {
  std::vector<DaemonAnnouncementMessage> live;
  for (DaemonEntry& entry : Entries())
    if (entry.alive) live.push_back(std::move(entry.announcement));
  return live;
}

bool PeerListsComplete(const std::vector<DaemonEntry>& entries) {
  std::set<std::string_view> known;
  for (const DaemonEntry& entry : entries) known.insert(entry.announcement.id);
  bool any_alive = false;
  for (const DaemonEntry& entry : entries) {
    if (!entry.alive) continue;
    any_alive = true;
    if (entry.announcement.peers.empty()) return false;  // its own discovery had not settled
    for (const std::string& peer : entry.announcement.peers)
      if (!known.contains(peer)) return false;
  }
  return any_alive;
}

DaemonsFound DaemonDirectory::WaitForDaemons(std::chrono::milliseconds timeout,
                                             std::chrono::milliseconds settle) const {
  const Clock::time_point deadline = DeadlineAfter(timeout);
  Clock::time_point last_change = Clock::now();
  int32_t last_matched = -1;
  for (;;) {
    dds_subscription_matched_status_t matched{};
    CheckDds(dds_get_subscription_matched_status(impl_->reader.get(), &matched),
             "dds_get_subscription_matched_status(foid_daemon)");
    const Clock::time_point now = Clock::now();
    if (static_cast<int32_t>(matched.current_count) != last_matched) {
      last_matched = static_cast<int32_t>(matched.current_count);
      last_change = now;
    }
    const std::vector<DaemonEntry> entries = Entries();
    const auto live = static_cast<std::size_t>(
        std::count_if(entries.begin(), entries.end(), [](const DaemonEntry& e) { return e.alive; }));
    // Each matched writer is one daemon; its TRANSIENT_LOCAL sample follows the match.
    const bool delivered = live > 0 && live >= static_cast<std::size_t>(matched.current_count);
    if (delivered && PeerListsComplete(entries)) return DaemonsFound::kComplete;
    if (delivered && now - last_change >= settle) return DaemonsFound::kSettled;
    if (now >= deadline) return live > 0 ? DaemonsFound::kAtTimeout : DaemonsFound::kNone;
    // Polled: a few reads of a handful of instances, only while a client starts.
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace foid::transport
