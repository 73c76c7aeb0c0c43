// libFuzzer target: any bytes as `foid query --where` conditions (one per line), through the
// client's QueryBodyFromConditions and then the daemon's reading of the body it builds
// (ReadQueryBody), as `foid query` sends it. Both may refuse with InvalidArgument only.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "client/query_filter.h"
#include "core/invalid_argument.h"
#include "core/job/json_text.h"
#include "server/request_decoder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> conditions(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') conditions.emplace_back();
    else conditions.back().push_back(static_cast<char>(data[i]));
  }
  try {
    const nlohmann::json body = foid::client::QueryBodyFromConditions(conditions);
    foid::transport::RequestMessage request{"fuzz", "fuzz", "query", foid::DumpJson(body)};
    (void)foid::server::ReadQueryBody(foid::server::DecodeRequestBody(request));
  } catch (const foid::InvalidArgument& error) {
    (void)foid::DumpJson(foid::ErrorDocument(error.field(), error.rule()));
  }
  return 0;
}
