#include "server/recent_replies.h"

#include <utility>

namespace foid::server {
namespace {

// DDS strings hold no NUL byte, so it cannot occur inside either part.
std::string Key(const std::string& request_id, const std::string& client_id) {
  return client_id + '\0' + request_id;
}

}  // namespace

RecentReplies::RecentReplies(std::size_t capacity, std::chrono::seconds lifetime,
                             std::function<Clock::time_point()> now)
    : capacity_(capacity), lifetime_(lifetime), now_(std::move(now)) {}

std::optional<transport::ReplyMessage> RecentReplies::Find(const std::string& request_id,
                                                           const std::string& client_id) {
  std::lock_guard lock(mutex_);
  Expire(now_());
  const auto found = replies_.find(Key(request_id, client_id));
  if (found == replies_.end()) return std::nullopt;
  return found->second.reply;
}

void RecentReplies::Remember(const transport::ReplyMessage& reply) {
  if (reply.status == transport::ReplyStatus::kInvalidRequest) RememberAnyStatus(reply);
}

void RecentReplies::RememberAnyStatus(const transport::ReplyMessage& reply) {
  if (capacity_ == 0) return;
  std::lock_guard lock(mutex_);
  const Clock::time_point now = now_();
  Expire(now);
  const std::string key = Key(reply.request_id, reply.client_id);
  if (replies_.count(key) > 0) return;
  while (replies_.size() >= capacity_) {
    replies_.erase(order_.front());
    order_.pop_front();
  }
  replies_.emplace(key, Entry{reply, now + lifetime_});
  order_.push_back(key);
}

void RecentReplies::Expire(Clock::time_point now) {
  // Entries expire in insertion order (one lifetime for all).
  while (!order_.empty() && replies_.at(order_.front()).expires <= now) {
    replies_.erase(order_.front());
    order_.pop_front();
  }
}

}  // namespace foid::server
