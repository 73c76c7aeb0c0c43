#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace foid::server {

// Messages between the supervisor and a worker: a task or a result, sent as one or more
// frames. A frame is a 4-byte little-endian header, then its payload bytes; the header's low
// 31 bits are the payload length and its top bit says that another frame of the same
// message follows. Both ends are pipes. A large result (a 10^7-sample simulation is ~700 MB
// of JSON) thus crosses the pipe in bounded pieces, and neither end ever announces or
// allocates more than one frame's worth ahead of the data it has read.

/// The largest payload one frame may carry (4 MiB). A longer announced length is a protocol
/// error: the stream is out of step or the peer is broken, and nothing sensible can follow.
inline constexpr std::size_t kMaxFramePayloadBytes = std::size_t{4} << 20;

/// The largest message (the sum of its frames' payloads, 2 GiB): a peer that streams more is
/// broken. Job results are far below it: admission bounds the work of a job.
inline constexpr std::size_t kMaxMessageBytes = std::size_t{2} << 30;

/// The header bit that says "another frame of this message follows".
inline constexpr std::uint32_t kFrameContinues = std::uint32_t{1} << 31;

/// A stream that breaks the frame format: an oversize length, or EOF inside a frame. Not an
/// InvalidArgument: no caller passed a bad value; the process at the other end of the pipe
/// broke the protocol (crashed mid-frame, or is not a foid worker), and the supervisor's
/// answer is to kill and restart it (WorkerProcess::RunTask), not to refuse a request.
class FrameProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes one message (as frames of at most kMaxFramePayloadBytes), blocking, through partial
/// writes and EINTR. A peer that has closed its end is std::system_error with EPIPE, never
/// SIGPIPE (the signal is held back for the calling thread during the write). Throws
/// InvalidArgument (field "message") if the message is longer than kMaxMessageBytes,
/// std::system_error for any other write error.
void WriteFrame(int fd, std::string_view payload);

/// Reads one message (all its frames), blocking. std::nullopt on EOF before the first byte
/// of a message. Throws FrameProtocolError for an oversize frame length, a message longer
/// than kMaxMessageBytes, or EOF inside a message, and std::system_error for a read error.
std::optional<std::string> ReadFrame(int fd);

/// How a wait for a frame ended.
enum class FrameWait {
  kDone,       ///< The frame was written / read (`payload` holds a read frame).
  kEndOfFile,  ///< Read: the peer closed before a frame began. Write: the peer is gone (EPIPE).
  kDeadline,   ///< The deadline passed first.
  kWoken,      ///< `wake_fd` became readable first (it is not read from).
};

struct FrameReadResult {
  FrameWait wait = FrameWait::kDone;
  std::string payload;
};

using FrameDeadline = std::chrono::steady_clock::time_point;

/// ReadFrame that gives up at `deadline`, or as soon as `wake_fd` (if ≥ 0, e.g. an eventfd)
/// is readable. A message that was partly read when it gives up is lost: the caller is
/// expected to drop the stream (kill the worker). `fd` may be blocking or not. Throws as
/// ReadFrame.
FrameReadResult ReadFrameUntil(int fd, FrameDeadline deadline, int wake_fd = -1);

/// WriteFrame that gives up at `deadline` or when `wake_fd` is readable, and reports a
/// closed peer as kEndOfFile instead of throwing. `fd` may be blocking or not (a
/// non-blocking fd lets a full pipe wait on the deadline too). Throws InvalidArgument
/// for a message over kMaxMessageBytes and std::system_error for other write errors.
FrameWait WriteFrameUntil(int fd, std::string_view payload, FrameDeadline deadline,
                          int wake_fd = -1);

}  // namespace foid::server
