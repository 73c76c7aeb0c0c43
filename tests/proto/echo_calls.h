#pragma once

#include <chrono>
#include <string>

#include "proto/request_client.h"

namespace foid::transport::test_support {

// Makes `calls` echo calls whose bodies name the client, and returns the index of the first
// one whose reply is missing, addressed to another client, or carries another body; -1 if
// every reply was right.
inline int FirstWrongEcho(RequestClient& client, int calls) {
  for (int i = 0; i < calls; ++i) {
    const std::string body = client.client_id() + " #" + std::to_string(i);
    const auto reply = client.Call("echo", body, std::chrono::seconds(20));
    if (!reply || reply->client_id != client.client_id() || reply->body != body) return i;
  }
  return -1;
}

}  // namespace foid::transport::test_support
