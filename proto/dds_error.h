#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace foid::transport {

// A Cyclone DDS call failed. The message names the call and dds_strretcode() of its result,
// e.g. "dds_write(foid_reply) failed: Timeout (-10)".
class DdsError : public std::runtime_error {
 public:
  DdsError(std::string_view call, std::int32_t return_code);

  std::int32_t return_code() const { return return_code_; }

 private:
  std::int32_t return_code_;
};

// Returns `return_code` when it is not an error (dds_* calls return entity handles, counts or
// DDS_RETCODE_OK as values >= 0); throws DdsError naming `call` otherwise.
std::int32_t CheckDds(std::int32_t return_code, std::string_view call);

}  // namespace foid::transport
