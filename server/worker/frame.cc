#include "server/worker/frame.h"

#include "core/invalid_argument.h"

#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <system_error>

namespace foid::server {
namespace {

constexpr std::size_t kHeaderBytes = 4;

std::system_error SystemError(const char* what) {
  return std::system_error(errno, std::generic_category(), what);
}

// Milliseconds for poll(): -1 for "no deadline", rounded up so that a wait never ends
// before the deadline it was asked for.
int PollTimeoutMs(FrameDeadline deadline) {
  if (deadline == FrameDeadline::max()) return -1;
  const auto left = deadline - std::chrono::steady_clock::now();
  if (left <= std::chrono::steady_clock::duration::zero()) return 0;
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  return static_cast<int>(std::min<decltype(ms)>(ms, 1 << 30));
}

// Waits until `fd` is ready for `events`. kDone also covers POLLHUP/POLLERR: the read or
// write that follows reports them as EOF or EPIPE.
FrameWait WaitReady(int fd, short events, FrameDeadline deadline, int wake_fd) {
  std::array<pollfd, 2> fds{pollfd{fd, events, 0}, pollfd{wake_fd, POLLIN, 0}};
  const nfds_t count = wake_fd >= 0 ? 2 : 1;
  while (true) {
    const int ready = poll(fds.data(), count, PollTimeoutMs(deadline));
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw SystemError("poll");
    }
    if (fds[0].revents != 0) return FrameWait::kDone;
    if (count == 2 && fds[1].revents != 0) return FrameWait::kWoken;
    if (ready == 0 && PollTimeoutMs(deadline) == 0) return FrameWait::kDeadline;
  }
}

// Holds SIGPIPE back for this thread while it writes, and swallows the one a write to a
// closed pipe raises: the daemon ignores SIGPIPE, but a frame writer must not depend on
// how its process set up signals (pipes have no MSG_NOSIGNAL).
class SigpipeSuppressor {
 public:
  SigpipeSuppressor() {
    sigemptyset(&sigpipe_);
    sigaddset(&sigpipe_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &sigpipe_, &previous_mask_);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
  }
  ~SigpipeSuppressor() { pthread_sigmask(SIG_SETMASK, &previous_mask_, nullptr); }
  SigpipeSuppressor(const SigpipeSuppressor&) = delete;
  SigpipeSuppressor& operator=(const SigpipeSuppressor&) = delete;

  // After EPIPE: discard the SIGPIPE that write raised (none if SIGPIPE is ignored).
  void DiscardRaised() {
    if (was_pending_) return;
    const timespec no_wait{0, 0};
    while (sigtimedwait(&sigpipe_, nullptr, &no_wait) < 0 && errno == EINTR) {
    }
  }

 private:
  sigset_t sigpipe_;
  sigset_t previous_mask_;
  bool was_pending_ = false;
};

// Writes all of `bytes`; kEndOfFile when the reader is gone.
FrameWait WriteAll(int fd, std::string_view bytes, FrameDeadline deadline, int wake_fd,
                   SigpipeSuppressor& sigpipe) {
  while (!bytes.empty()) {
    const FrameWait wait = WaitReady(fd, POLLOUT, deadline, wake_fd);
    if (wait != FrameWait::kDone) return wait;
    const ssize_t written = write(fd, bytes.data(), bytes.size());
    if (written < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      if (errno == EPIPE) {
        sigpipe.DiscardRaised();
        return FrameWait::kEndOfFile;
      }
      throw SystemError("write");
    }
    bytes.remove_prefix(static_cast<std::size_t>(written));
  }
  return FrameWait::kDone;
}

// Reads exactly `size` bytes into `out`. kEndOfFile only if the stream ends before the
// first byte and `at_frame_start`; EOF anywhere else breaks the frame.
FrameWait ReadAll(int fd, char* out, std::size_t size, FrameDeadline deadline, int wake_fd,
                  bool at_frame_start) {
  std::size_t done = 0;
  while (done < size) {
    const FrameWait wait = WaitReady(fd, POLLIN, deadline, wake_fd);
    if (wait != FrameWait::kDone) return wait;
    const ssize_t got = read(fd, out + done, size - done);
    if (got < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw SystemError("read");
    }
    if (got == 0) {
      if (at_frame_start && done == 0) return FrameWait::kEndOfFile;
      throw FrameProtocolError("frame: the stream ended inside a frame (" +
                               std::to_string(done) + " of " + std::to_string(size) +
                               (at_frame_start ? " header bytes)" : " payload bytes)"));
    }
    done += static_cast<std::size_t>(got);
  }
  return FrameWait::kDone;
}

void RequireMessageSize(std::size_t size) {
  Require(size <= kMaxMessageBytes, "message",
          "must be at most " + std::to_string(kMaxMessageBytes) + " bytes (got " +
              std::to_string(size) + ")");
}

std::array<char, kHeaderBytes> Header(std::uint32_t word) {
  return {static_cast<char>(word & 0xffu), static_cast<char>((word >> 8) & 0xffu),
          static_cast<char>((word >> 16) & 0xffu), static_cast<char>((word >> 24) & 0xffu)};
}

}  // namespace

FrameWait WriteFrameUntil(int fd, std::string_view payload, FrameDeadline deadline,
                          int wake_fd) {
  RequireMessageSize(payload.size());
  SigpipeSuppressor sigpipe;
  // An empty message is one empty frame; otherwise frames of at most the maximum.
  do {
    const std::string_view piece = payload.substr(0, kMaxFramePayloadBytes);
    payload.remove_prefix(piece.size());
    const auto word = static_cast<std::uint32_t>(piece.size()) |
                      (payload.empty() ? std::uint32_t{0} : kFrameContinues);
    const std::array<char, kHeaderBytes> header = Header(word);
    FrameWait wait = WriteAll(fd, std::string_view(header.data(), header.size()), deadline,
                              wake_fd, sigpipe);
    if (wait == FrameWait::kDone) wait = WriteAll(fd, piece, deadline, wake_fd, sigpipe);
    if (wait != FrameWait::kDone) return wait;
  } while (!payload.empty());
  return FrameWait::kDone;
}

void WriteFrame(int fd, std::string_view payload) {
  if (WriteFrameUntil(fd, payload, FrameDeadline::max()) == FrameWait::kEndOfFile)
    throw std::system_error(EPIPE, std::generic_category(), "write");
}

FrameReadResult ReadFrameUntil(int fd, FrameDeadline deadline, int wake_fd) {
  FrameReadResult result;
  bool continues = true;
  for (bool first = true; continues; first = false) {
    std::array<unsigned char, kHeaderBytes> header{};
    result.wait = ReadAll(fd, reinterpret_cast<char*>(header.data()), header.size(), deadline,
                          wake_fd, first);
    if (result.wait != FrameWait::kDone) break;
    const std::uint32_t word = std::uint32_t{header[0]} | (std::uint32_t{header[1]} << 8) |
                               (std::uint32_t{header[2]} << 16) |
                               (std::uint32_t{header[3]} << 24);
    continues = (word & kFrameContinues) != 0;
    const std::size_t size = word & ~kFrameContinues;
    if (size > kMaxFramePayloadBytes)
      throw FrameProtocolError("frame: announced length " + std::to_string(size) +
                               " exceeds the maximum of " +
                               std::to_string(kMaxFramePayloadBytes) + " bytes");
    const std::size_t before = result.payload.size();
    if (before + size > kMaxMessageBytes)
      throw FrameProtocolError("frame: the message grew past the maximum of " +
                               std::to_string(kMaxMessageBytes) + " bytes");
    result.payload.resize(before + size);
    result.wait = ReadAll(fd, result.payload.data() + before, size, deadline, wake_fd, false);
    if (result.wait != FrameWait::kDone) break;
  }
  if (result.wait != FrameWait::kDone) result.payload.clear();
  return result;
}

std::optional<std::string> ReadFrame(int fd) {
  FrameReadResult result = ReadFrameUntil(fd, FrameDeadline::max());
  if (result.wait == FrameWait::kEndOfFile) return std::nullopt;
  return std::move(result.payload);
}

}  // namespace foid::server
