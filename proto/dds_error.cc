#include "proto/dds_error.h"

#include <dds/dds.h>

namespace foid::transport {
namespace {

std::string Describe(std::string_view call, std::int32_t return_code) {
  std::string message(call);
  message += " failed: ";
  message += dds_strretcode(return_code);
  message += " (" + std::to_string(return_code) + ")";
  return message;
}

}  // namespace

DdsError::DdsError(std::string_view call, std::int32_t return_code)
    : std::runtime_error(Describe(call, return_code)), return_code_(return_code) {}

std::int32_t CheckDds(std::int32_t return_code, std::string_view call) {
  if (return_code < 0) throw DdsError(call, return_code);
  return return_code;
}

}  // namespace foid::transport
