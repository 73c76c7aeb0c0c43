#include "server/disk_full_spell.h"

#include <algorithm>

namespace foid::server {

bool DiskFullSpell::Failed(Clock::time_point now) {
  if (!began_) {
    began_ = now;
    wait_ = kFirstRetry;
    next_retry_ = now + wait_;
    return true;
  }
  if (now < next_retry_) return false;
  wait_ = std::min(wait_ * 2, kLongestRetry);
  next_retry_ = now + wait_;
  return false;
}

std::optional<DiskFullSpell::Clock::duration> DiskFullSpell::Ended(Clock::time_point now) {
  if (!began_) return std::nullopt;
  const Clock::duration lasted = now - *began_;
  began_.reset();
  return lasted;
}

}  // namespace foid::server
