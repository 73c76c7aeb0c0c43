// libFuzzer target: any bytes as what a client sends foidd's HTTP front before it is parsed
// (ClassifyRequestHead) and as an Authorization header (AuthorizationCarries, through the
// guard). None may crash, read out of bounds or throw.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "server/http/request_guard.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)foid::server::ClassifyRequestHead(bytes);
  const std::string token = "0123456789abcdefXYZ";
  (void)foid::server::AuthorizationCarries(bytes, token);
  (void)foid::server::RefuseHttpRequest({bytes.substr(0, 8), bytes, size % 2 == 0}, token);
  return 0;
}
