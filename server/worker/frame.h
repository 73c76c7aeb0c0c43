#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace foid::server {

// Frames between the supervisor and a worker: a 4-byte little-endian payload length, then
// the payload bytes. Both ends are pipes; a frame is the whole of one task or one result.

/// The largest payload a frame may carry. A longer announced length is a protocol error:
/// the stream is out of step or the peer is broken, and nothing sensible can follow.
inline constexpr std::size_t kMaxFramePayloadBytes = std::size_t{64} << 20;

/// A stream that breaks the frame format: an oversize length, or EOF inside a frame.
class FrameProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes one frame, blocking, through partial writes and EINTR. A peer that has closed its
/// end is std::system_error with EPIPE, never SIGPIPE (the signal is held back for the
/// calling thread during the write). Throws std::invalid_argument if the payload is longer
/// than kMaxFramePayloadBytes, std::system_error for any other write error.
void WriteFrame(int fd, std::string_view payload);

/// Reads one frame, blocking. std::nullopt on EOF before the first byte of a frame.
/// Throws FrameProtocolError for an oversize length or EOF inside a frame, and
/// std::system_error for a read error.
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
/// is readable. A frame that was partly read when it gives up is lost: the caller is
/// expected to drop the stream (kill the worker). `fd` may be blocking or not. Throws as
/// ReadFrame.
FrameReadResult ReadFrameUntil(int fd, FrameDeadline deadline, int wake_fd = -1);

/// WriteFrame that gives up at `deadline` or when `wake_fd` is readable, and reports a
/// closed peer as kEndOfFile instead of throwing. `fd` may be blocking or not (a
/// non-blocking fd lets a full pipe wait on the deadline too). Throws std::invalid_argument
/// for an oversize payload and std::system_error for other write errors.
FrameWait WriteFrameUntil(int fd, std::string_view payload, FrameDeadline deadline,
                          int wake_fd = -1);

}  // namespace foid::server
