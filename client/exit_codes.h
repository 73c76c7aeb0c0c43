#pragma once

namespace foid::client {

// What `foid` returns (README "Exit codes"). Scripts depend on these: never renumber.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitJobFailed = 1;     // the job ran and failed, or was cancelled
inline constexpr int kExitInvalidInput = 2;  // command line, spec or data rejected (here or by foidd)
inline constexpr int kExitInternalError = 3; // a bug or an I/O failure, in foid or foidd
inline constexpr int kExitNotFound = 4;      // no job has that id
inline constexpr int kExitNoDaemon = 5;      // no foidd answered within --timeout
inline constexpr int kExitNotFinished = 6;   // result of an unfinished job; wait --max-wait passed
inline constexpr int kExitNotPermitted = 7;  // submit or cancel by an identity whose role forbids it

}  // namespace foid::client
