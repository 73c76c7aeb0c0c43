#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "proto/participant.h"
#include "proto/request_server.h"
#include "proto/wire_messages.h"

namespace foid::transport::test_support {

// `bytes` of printable text that is not periodic in any small power of two (so a misplaced
// fragment shows), for the large-body tests.
inline std::string PatternText(std::size_t bytes) {
  std::string text(bytes, ' ');
  for (std::size_t i = 0; i < bytes; ++i) text[i] = static_cast<char>('a' + (i * 7 + i / 97) % 26);
  return text;
}

// The methods the proto tests call, answered in-process (ServiceThread) or from another
// process (test_service_main.cc):
//   echo          reply body = request body
//   size          reply body = the request body's size in bytes
//   not-found     status kNotFound, error "job: unknown", empty body
//   ignore-first  drops the first delivery of each request id; replies "delivery N" after
//   forge         replies "forged-for:<body>" and, besides, a reply to this client with
//                 request_id = the body: a reply the client must not see if it calls with
//                 that id later
//   publish       publishes queued / running / done for job id = body, then replies
class TestService {
 public:
  std::vector<ReplyMessage> Handle(const RequestMessage& request, RequestServer& server) {
    const int delivery = ++deliveries_[request.request_id];
    auto reply = [&request](std::string body) {
      return ReplyMessage{request.request_id, request.client_id, ReplyStatus::kOk, "",
                          std::move(body)};
    };
    if (request.method == "echo") return {reply(request.body)};
    if (request.method == "size") return {reply(std::to_string(request.body.size()))};
    if (request.method == "not-found") {
      return {ReplyMessage{request.request_id, request.client_id, ReplyStatus::kNotFound,
                           "job: unknown", ""}};
    }
    if (request.method == "ignore-first") {
      if (delivery == 1) return {};
      return {reply("delivery " + std::to_string(delivery))};
    }
    if (request.method == "forge") {
      ReplyMessage forged{request.body, request.client_id, ReplyStatus::kOk, "", "forged"};
      return {std::move(forged), reply("forged-for:" + request.body)};
    }
    if (request.method == "publish") {
      server.PublishJobEvent({request.body, "queued", 0.0, ""});
      server.PublishJobEvent({request.body, "running", 0.5, "half way"});
      server.PublishJobEvent({request.body, "done", 1.0, ""});
      return {reply("published")};
    }
    return {ReplyMessage{request.request_id, request.client_id, ReplyStatus::kInvalidRequest,
                         "method: unknown", ""}};
  }

 private:
  std::map<std::string, int> deliveries_;  // request id -> deliveries seen
};

// A RequestServer on its own participant, answering TestService in a thread until destroyed.
class ServiceThread {
 public:
  explicit ServiceThread(std::uint32_t domain_id)
      : participant_(domain_id), server_(participant_), thread_([this] { Run(); }) {}

  ~ServiceThread() {
    stop_ = true;
    server_.Wake();
    thread_.join();
  }

  ServiceThread(const ServiceThread&) = delete;
  ServiceThread& operator=(const ServiceThread&) = delete;

  RequestServer& server() { return server_; }

 private:
  void Run() {
    TestService service;
    while (!stop_) {
      for (const RequestMessage& request : server_.WaitForRequests(std::chrono::seconds(10))) {
        for (const ReplyMessage& reply : service.Handle(request, server_)) {
          server_.SendReply(reply);
        }
      }
    }
  }

  Participant participant_;
  RequestServer server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: starts once everything it uses exists
};

}  // namespace foid::transport::test_support
