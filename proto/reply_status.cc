#include "proto/reply_status.h"

namespace foid::transport {

const char* ToString(ReplyStatus status) {
  switch (status) {
    case ReplyStatus::kOk: return "ok";
    case ReplyStatus::kJobFailed: return "job-failed";
    case ReplyStatus::kInvalidRequest: return "invalid-request";
    case ReplyStatus::kInternalError: return "internal-error";
    case ReplyStatus::kNotFound: return "not-found";
    case ReplyStatus::kUnavailable: return "unavailable";
    case ReplyStatus::kNotPermitted: return "not-permitted";
  }
  return "unknown";
}

}  // namespace foid::transport
