#include "server/worker/frame.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <random>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace foid::server {
namespace {

using Clock = std::chrono::steady_clock;

class FrameTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(pipe2(fds_.data(), O_CLOEXEC), 0); }
  void TearDown() override {
    CloseRead();
    CloseWrite();
  }
  int read_fd() const { return fds_[0]; }
  int write_fd() const { return fds_[1]; }
  void CloseRead() { CloseEnd(0); }
  void CloseWrite() { CloseEnd(1); }
  void WriteRaw(const std::vector<unsigned char>& bytes) {
    ASSERT_EQ(write(write_fd(), bytes.data(), bytes.size()),
              static_cast<ssize_t>(bytes.size()));
  }

 private:
  void CloseEnd(int end) {
    if (fds_[end] >= 0) close(fds_[end]);
    fds_[end] = -1;
  }
  std::array<int, 2> fds_{-1, -1};
};

std::string RandomBytes(std::size_t size, unsigned seed) {
  std::mt19937 generator(seed);
  std::string bytes(size, '\0');
  for (char& byte : bytes) byte = static_cast<char>(generator() & 0xffu);
  return bytes;
}

TEST_F(FrameTest, RoundTripsEmptySmallAndLargePayloadsThenEndOfFile) {
  // 9 MiB of random bytes (zeros included) is far more than the pipe holds, so the
  // writer must survive partial writes while the reader drains.
  const std::vector<std::string> payloads{"", "hello", RandomBytes(9u << 20, 7), ""};
  std::thread writer([&] {
    for (const std::string& payload : payloads) WriteFrame(write_fd(), payload);
    CloseWrite();
  });
  for (const std::string& expected : payloads) {
    const std::optional<std::string> frame = ReadFrame(read_fd());
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->size(), expected.size());
    EXPECT_TRUE(*frame == expected);
  }
  EXPECT_FALSE(ReadFrame(read_fd()).has_value());
  writer.join();
}

TEST_F(FrameTest, HeaderIsLittleEndianLength) {
  WriteFrame(write_fd(), std::string(0x0102, 'x'));
  std::array<unsigned char, 4> header{};
  ASSERT_EQ(read(read_fd(), header.data(), header.size()), 4);
  EXPECT_EQ(header, (std::array<unsigned char, 4>{0x02, 0x01, 0x00, 0x00}));
}

TEST_F(FrameTest, OversizeLengthIsAProtocolError) {
  const std::size_t too_long = kMaxFramePayloadBytes + 1;
  WriteRaw({static_cast<unsigned char>(too_long & 0xff),
            static_cast<unsigned char>((too_long >> 8) & 0xff),
            static_cast<unsigned char>((too_long >> 16) & 0xff),
            static_cast<unsigned char>((too_long >> 24) & 0xff)});
  EXPECT_THROW(ReadFrame(read_fd()), FrameProtocolError);
}

TEST_F(FrameTest, MaximumLengthIsAcceptedAsALength) {
  // Exactly the maximum is legal: the read fails only because the payload never comes.
  const std::size_t longest = kMaxFramePayloadBytes;
  WriteRaw({static_cast<unsigned char>(longest & 0xff),
            static_cast<unsigned char>((longest >> 8) & 0xff),
            static_cast<unsigned char>((longest >> 16) & 0xff),
            static_cast<unsigned char>((longest >> 24) & 0xff)});
  CloseWrite();
  try {
    ReadFrame(read_fd());
    FAIL() << "a frame without its payload was accepted";
  } catch (const FrameProtocolError& error) {
    EXPECT_NE(std::string(error.what()).find("ended inside a frame"), std::string::npos)
        << error.what();
  }
}

TEST_F(FrameTest, AMessageLongerThanAFrameCrossesAsSeveralFrames) {
  // 2.5 frames: two full frames with the continuation bit, then a half one without it. A
  // reader thread drains the pipe while the writer blocks on it.
  std::string message(kMaxFramePayloadBytes * 5 / 2, '\0');
  for (std::size_t i = 0; i < message.size(); ++i) message[i] = static_cast<char>(i * 31 / 7);
  std::vector<std::uint32_t> headers;
  std::string reassembled;
  std::thread reader([&] {
    while (true) {
      std::array<unsigned char, 4> header{};
      if (read(read_fd(), header.data(), 1) != 1) return;
      std::size_t got = 1;
      while (got < 4) got += static_cast<std::size_t>(read(read_fd(), header.data() + got, 4 - got));
      const std::uint32_t word = header[0] | (header[1] << 8) | (header[2] << 16) |
                                 (std::uint32_t{header[3]} << 24);
      headers.push_back(word);
      std::string payload(word & ~kFrameContinues, '\0');
      std::size_t done = 0;
      while (done < payload.size())
        done += static_cast<std::size_t>(read(read_fd(), payload.data() + done, payload.size() - done));
      reassembled += payload;
      if ((word & kFrameContinues) == 0) return;
    }
  });
  WriteFrame(write_fd(), message);
  reader.join();
  const auto full = static_cast<std::uint32_t>(kMaxFramePayloadBytes);
  EXPECT_EQ(headers, (std::vector<std::uint32_t>{full | kFrameContinues, full | kFrameContinues,
                                                  full / 2}));
  EXPECT_TRUE(reassembled == message);
}

TEST_F(FrameTest, ReadReassemblesAMultiFrameMessage) {
  std::string message(kMaxFramePayloadBytes * 2 + 3, 'm');
  message.back() = 'z';
  std::thread writer([&] { WriteFrame(write_fd(), message); });
  const std::optional<std::string> read_back = ReadFrame(read_fd());
  writer.join();
  ASSERT_TRUE(read_back.has_value());
  EXPECT_TRUE(*read_back == message);
}

TEST_F(FrameTest, EndOfFileBetweenFramesOfAMessageIsAProtocolError) {
  // One frame that announces another, then EOF.
  WriteRaw({2, 0, 0, 0x80, 'a', 'b'});
  CloseWrite();
  EXPECT_THROW(ReadFrame(read_fd()), FrameProtocolError);
}

TEST_F(FrameTest, EndOfFileInsideAFrameIsAProtocolError) {
  WriteRaw({10, 0, 0, 0, 'a', 'b', 'c'});
  CloseWrite();
  EXPECT_THROW(ReadFrame(read_fd()), FrameProtocolError);
}

TEST_F(FrameTest, EndOfFileInsideAHeaderIsAProtocolError) {
  WriteRaw({10, 0});
  CloseWrite();
  EXPECT_THROW(ReadFrame(read_fd()), FrameProtocolError);
}

TEST_F(FrameTest, WriteToAClosedPipeIsEpipeWithoutSigpipe) {
  // SIGPIPE keeps its default disposition in this test binary: if it were raised, the
  // test process would die.
  CloseRead();
  try {
    WriteFrame(write_fd(), "nobody listens");
    FAIL() << "write to a closed pipe succeeded";
  } catch (const std::system_error& error) {
    EXPECT_EQ(error.code().value(), EPIPE);
  }
  EXPECT_EQ(WriteFrameUntil(write_fd(), "again", Clock::now() + std::chrono::seconds(1)),
            FrameWait::kEndOfFile);
  sigset_t pending;
  sigpending(&pending);
  EXPECT_EQ(sigismember(&pending, SIGPIPE), 0);
}

TEST_F(FrameTest, ReadUntilReturnsAtTheDeadline) {
  const auto start = Clock::now();
  const FrameReadResult result =
      ReadFrameUntil(read_fd(), start + std::chrono::milliseconds(50));
  EXPECT_EQ(result.wait, FrameWait::kDeadline);
}

TEST_F(FrameTest, ReadUntilReturnsWhenWoken) {
  const int wake = eventfd(0, EFD_CLOEXEC);
  ASSERT_GE(wake, 0);
  const std::uint64_t one = 1;
  ASSERT_EQ(write(wake, &one, sizeof one), static_cast<ssize_t>(sizeof one));
  EXPECT_EQ(ReadFrameUntil(read_fd(), FrameDeadline::max(), wake).wait, FrameWait::kWoken);
  close(wake);
}

TEST_F(FrameTest, ReadUntilPrefersAFrameThatIsThere) {
  WriteFrame(write_fd(), "ready");
  const FrameReadResult result = ReadFrameUntil(read_fd(), Clock::now());
  EXPECT_EQ(result.wait, FrameWait::kDone);
  EXPECT_EQ(result.payload, "ready");
}

TEST_F(FrameTest, WriteUntilHonoursTheDeadlineOnAFullPipe) {
  ASSERT_EQ(fcntl(write_fd(), F_SETFL, O_NONBLOCK), 0);
  const auto start = Clock::now();
  EXPECT_EQ(WriteFrameUntil(write_fd(), std::string(4u << 20, 'x'),
                            start + std::chrono::milliseconds(50)),
            FrameWait::kDeadline);
}

}  // namespace
}  // namespace foid::server
