#pragma once

#include <cstdint>

namespace foid::transport {

// The status code of a Reply (the `status` field of foid.idl's Reply). Persisted on the wire:
// the values are fixed; add new ones at the end.
enum class ReplyStatus : std::int32_t {
  kOk = 0,
  kJobFailed = 1,       // the call was valid, the job it concerns failed
  kInvalidRequest = 2,  // unknown method, malformed or oversized body ("field: rule" in error)
  kInternalError = 3,   // the daemon failed while handling a valid request
  kNotFound = 4,        // no such job
  kUnavailable = 5,     // the daemon cannot take the request now (shutting down, full)
  kNotPermitted = 6,    // a submit or cancel that did not come on the control topic
};

// "ok", "job-failed", "invalid-request", "internal-error", "not-found", "unavailable",
// "not-permitted";
// "unknown" for a value outside the enumeration (a newer peer).
const char* ToString(ReplyStatus status);

}  // namespace foid::transport
