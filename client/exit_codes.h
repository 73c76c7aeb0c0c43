#pragma once

#include "proto/reply_status.h"

namespace foid::client {

// What `foid` returns (docs/client.md "Exit codes and errors"). Scripts depend on these: never renumber.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitJobFailed = 1;     // the job ran and failed, or was cancelled
inline constexpr int kExitInvalidInput = 2;  // command line, spec or data rejected (here or by foidd)
inline constexpr int kExitInternalError = 3; // a bug or an I/O failure, in foid or foidd
inline constexpr int kExitNotFound = 4;      // no job has that id
inline constexpr int kExitNoDaemon = 5;      // no foidd answered within --timeout
inline constexpr int kExitNotFinished = 6;   // result of an unfinished job; wait --max-wait passed
inline constexpr int kExitNotPermitted = 7;  // submit or cancel by an identity whose role forbids it

/// The exit code of a foidd reply's status: every command that ends on a reply maps it so.
constexpr int ExitCodeOf(transport::ReplyStatus status) {
  switch (status) {
    case transport::ReplyStatus::kOk: return kExitSuccess;
    case transport::ReplyStatus::kJobFailed: return kExitJobFailed;
    case transport::ReplyStatus::kInvalidRequest: return kExitInvalidInput;
    case transport::ReplyStatus::kInternalError: return kExitInternalError;
    case transport::ReplyStatus::kNotFound: return kExitNotFound;
    case transport::ReplyStatus::kUnavailable: return kExitNotFinished;
    case transport::ReplyStatus::kNotPermitted: return kExitNotPermitted;
  }
  return kExitInternalError;
}

}  // namespace foid::client
