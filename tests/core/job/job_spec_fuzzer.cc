// libFuzzer target: any bytes as a job spec file, through the parser `foid run`, `foid submit`
// and foidd share (ParseJsonText, then ParseJobSpec). A refusal is InvalidArgument whose
// error document encodes; anything else escaping, a crash, a leak or UB is a finding.
// Built by -DFOID_BUILD_FUZZERS=ON (tests/fuzzers.cmake); run by tests/run_fuzzers.sh.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/invalid_argument.h"
#include "core/job/job_spec.h"
#include "core/job/json_text.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const foid::JobSpec spec = foid::ParseJobSpec(foid::ParseJsonText(text, "(document)"));
    (void)spec;
  } catch (const foid::InvalidArgument& error) {
    (void)foid::DumpJson(foid::ErrorDocument(error.field(), error.rule()));
  }
  return 0;
}
