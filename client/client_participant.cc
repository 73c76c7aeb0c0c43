#include "client/client_participant.h"

#include <cstdlib>

#include "client/command_error.h"
#include "client/exit_codes.h"

namespace foid::client {
namespace {

constexpr const char* kUriVariable = "CYCLONEDDS_URI";

// Sets the variable for its lifetime and puts back the previous value (or its absence), also
// when the participant's creation throws.
class ScopedEnvironmentValue {
 public:
  ScopedEnvironmentValue(const char* name, const std::string& value) : name_(name) {
    if (const char* previous = std::getenv(name)) previous_ = previous;
    setenv(name, value.c_str(), /*overwrite=*/1);
  }
  ~ScopedEnvironmentValue() {
    if (previous_) setenv(name_, previous_->c_str(), /*overwrite=*/1);
    else unsetenv(name_);
  }
  ScopedEnvironmentValue(const ScopedEnvironmentValue&) = delete;
  ScopedEnvironmentValue& operator=(const ScopedEnvironmentValue&) = delete;

 private:
  const char* name_;
  std::optional<std::string> previous_;
};

}  // namespace

std::string ClientDdsConfig(const char* user_uri) {
  if (user_uri == nullptr || *user_uri == '\0') return kClientConfigFragment;
  return std::string(user_uri) + "," + kClientConfigFragment;
}

transport::Participant CreateClientParticipant(std::optional<std::uint32_t> domain_id,
                                               const std::string& security_folder) {
  const ScopedEnvironmentValue config(kUriVariable, ClientDdsConfig(std::getenv(kUriVariable)));
  try {
    return transport::Participant(domain_id, security_folder);
  } catch (const transport::SecurityConfigError& error) {
    throw CommandError("--security", error.what(), kExitInvalidInput);
  }
}

}  // namespace foid::client
