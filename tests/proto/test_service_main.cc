// The TestService in a process of its own, for the proto tests that cross the loopback network.
// Usage: proto_test_service DOMAIN_ID. Runs until its standard input closes (the test holds
// the other end of a pipe, so a test that dies takes this process with it).
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <thread>

#include "tests/proto/test_service.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DOMAIN_ID\n", argv[0]);
    return 2;
  }
  try {
    using namespace foid::transport;
    Participant participant(static_cast<std::uint32_t>(std::strtoul(argv[1], nullptr, 10)));
    RequestServer server(participant);
    std::atomic<bool> stop{false};
    std::thread stdin_watch([&] {
      char byte;
      while (read(STDIN_FILENO, &byte, 1) > 0) {
      }
      stop = true;
      server.Wake();
    });
    try {
      test_support::TestService service;
      while (!stop) {
        for (const RequestMessage& request : server.WaitForRequests(std::chrono::seconds(10))) {
          for (const ReplyMessage& reply : service.Handle(request, server)) server.SendReply(reply);
        }
      }
    } catch (const std::exception& error) {
      std::fprintf(stderr, "proto_test_service: %s\n", error.what());
      std::_Exit(1);  // stdin_watch is still blocked in read()
    }
    stdin_watch.join();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "proto_test_service: %s\n", error.what());
    return 1;
  }
  return 0;
}
