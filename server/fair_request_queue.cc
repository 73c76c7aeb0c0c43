#include "server/fair_request_queue.h"

#include <algorithm>
#include <utility>

namespace foid::server {
namespace {

// Idle senders (nothing queued, no open spell) are forgotten once more than this many are
// known, so that a program that joins with a new participant for every request cannot grow
// the map without bound. A forgotten sender starts again with a full burst.
constexpr std::size_t kTrackedSenders = 4096;

// A spell of drops ends once the sender's queue has drained and this long has passed since its
// last drop.
constexpr std::chrono::seconds kSpellQuiet(1);

// The key a request is queued under: the DDS participant that wrote it, as RequestServer
// reads it from the sample; a request without one (a test) falls back to its client id.
std::string SenderOf(const transport::RequestMessage& request) {
  return request.sender.empty() ? "client " + request.client_id : request.sender;
}

}  // namespace

FairRequestQueue::FairRequestQueue(FairnessLimits limits, std::function<Clock::time_point()> now)
    : limits_(limits), now_(std::move(now)) {}

double FairRequestQueue::TokensAt(const Sender& sender, Clock::time_point now) const {
  const double elapsed = std::chrono::duration<double>(now - sender.refilled_at).count();
  return std::min(limits_.burst, sender.tokens + elapsed * limits_.served_per_second);
}

void FairRequestQueue::Drop(const std::string& name, Sender& sender, const std::string& reason) {
  sender.last_drop = now_();
  if (sender.dropped_in_spell++ > 0) return;
  open_spells_.insert(name);
  notices_.push_back(name + " sends requests faster than it is served (" + reason +
                     "): its further requests are dropped unanswered until it slows down");
}

bool FairRequestQueue::EvictForBytes(const std::string& adding) {
  auto heaviest = senders_.end();
  for (auto it = senders_.begin(); it != senders_.end(); ++it)
    if (heaviest == senders_.end() || it->second.bytes > heaviest->second.bytes) heaviest = it;
  if (heaviest == senders_.end() || heaviest->first == adding || heaviest->second.requests.empty())
    return false;
  Sender& victim = heaviest->second;
  queued_bytes_ -= victim.requests.back().body.size();
  victim.bytes -= victim.requests.back().body.size();
  victim.requests.pop_back();
  --queued_requests_;
  Drop(heaviest->first, victim, "the request bytes foidd holds are full");
  if (victim.requests.empty())
    turns_.erase(std::find(turns_.begin(), turns_.end(), heaviest->first));
  return true;
}

void FairRequestQueue::ForgetIdleSenders() {
  for (auto it = senders_.begin(); it != senders_.end();) {
    if (it->second.requests.empty() && it->second.dropped_in_spell == 0)
      it = senders_.erase(it);
    else
      ++it;
  }
}

bool FairRequestQueue::Add(transport::RequestMessage request) {
  const std::string name = SenderOf(request);
  if (senders_.size() >= kTrackedSenders && senders_.find(name) == senders_.end())
    ForgetIdleSenders();
  const auto [it, fresh] = senders_.try_emplace(name);
  Sender& sender = it->second;
  if (fresh) {
    sender.tokens = limits_.burst;
    sender.refilled_at = now_();
  }
  if (sender.requests.size() >= limits_.queued_per_sender) {
    Drop(name, sender, std::to_string(limits_.queued_per_sender) + " requests queued");
    return false;
  }
  const std::size_t bytes = request.body.size();
  while (queued_bytes_ + bytes > limits_.queued_bytes) {
    if (!EvictForBytes(name)) {
      Drop(name, sender, "the request bytes foidd holds are full");
      return false;
    }
  }
  sender.bytes += bytes;
  queued_bytes_ += bytes;
  ++queued_requests_;
  // A sender is in turns_ exactly while it has requests queued.
  if (sender.requests.empty()) turns_.push_back(name);
  sender.requests.push_back(std::move(request));
  return true;
}

std::optional<transport::RequestMessage> FairRequestQueue::Next() {
  const Clock::time_point now = now_();
  for (std::size_t tried = 0, turns = turns_.size(); tried < turns; ++tried) {
    std::string name = std::move(turns_.front());
    turns_.pop_front();
    Sender& sender = senders_.at(name);
    sender.tokens = TokensAt(sender, now);
    sender.refilled_at = now;
    const bool backlog = sender.requests.size() > 1;
    if (backlog && sender.tokens < 1) {
      turns_.push_back(std::move(name));
      continue;
    }
    sender.tokens = std::max(0.0, sender.tokens - 1);
    transport::RequestMessage request = std::move(sender.requests.front());
    sender.requests.pop_front();
    sender.bytes -= request.body.size();
    queued_bytes_ -= request.body.size();
    --queued_requests_;
    if (!sender.requests.empty()) turns_.push_back(std::move(name));
    return request;
  }
  return std::nullopt;
}

std::optional<FairRequestQueue::Clock::duration> FairRequestQueue::ReadyIn() const {
  if (turns_.empty()) return std::nullopt;
  const Clock::time_point now = now_();
  double soonest = -1;
  for (const std::string& name : turns_) {
    const Sender& sender = senders_.at(name);
    if (sender.requests.size() == 1) return Clock::duration::zero();  // served whatever its rate
    const double tokens = TokensAt(sender, now);
    const double wait = tokens >= 1 ? 0 : (1 - tokens) / limits_.served_per_second;
    if (soonest < 0 || wait < soonest) soonest = wait;
  }
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(soonest));
}

std::vector<std::string> FairRequestQueue::TakeNotices() {
  const Clock::time_point now = now_();
  for (auto it = open_spells_.begin(); it != open_spells_.end();) {
    Sender& sender = senders_.at(*it);
    if (!sender.requests.empty() || now - sender.last_drop < kSpellQuiet) {
      ++it;
      continue;
    }
    notices_.push_back(*it + " has slowed down: " +
                       std::to_string(sender.dropped_in_spell) +
                       " of its requests were dropped unanswered");
    sender.dropped_in_spell = 0;
    it = open_spells_.erase(it);
  }
  return std::exchange(notices_, {});
}

}  // namespace foid::server
