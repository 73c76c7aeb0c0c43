// libFuzzer target: any bytes as a request written straight onto the DDS topic. The first
// byte picks the method, the rest is the body; foidd's reading of it (DecodeRequestBody, then
// the reader of that method's body, or the spec parser for submit) must refuse bad input with
// InvalidArgument, and the error document must encode (DumpJson), whatever the bytes.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/invalid_argument.h"
#include "core/job/job_spec.h"
#include "core/job/json_text.h"
#include "server/request_decoder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  foid::transport::RequestMessage request;
  request.request_id = "fuzz";
  request.body.assign(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    const nlohmann::json body = foid::server::DecodeRequestBody(request);
    switch (data[0] % 6) {
      case 0: (void)foid::ParseJobSpec(body); break;  // submit's admission check
      case 1: (void)foid::server::ReadJobId(body); break;  // status, result, cancel
      case 2: (void)foid::server::ReadListBody(body); break;
      case 3: (void)foid::server::ReadPruneBody(body); break;
      case 4: (void)foid::server::ReadBackupBody(body); break;
      default: (void)foid::server::ReadQueryBody(body); break;
    }
  } catch (const foid::InvalidArgument& error) {
    (void)foid::DumpJson(foid::ErrorDocument(error.field(), error.rule()));
  }
  return 0;
}
