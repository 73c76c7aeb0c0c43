#include "client/command_error.h"

#include <utility>

#include "client/exit_codes.h"
#include "core/invalid_argument.h"

namespace foid::client {

CommandError::CommandError(std::string field, std::string rule, int exit_code)
    : std::runtime_error(field + ": " + rule),
      field_(std::move(field)),
      rule_(std::move(rule)),
      exit_code_(exit_code) {}

CommandError CommandErrorOf(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const CommandError& command) {
    return command;
  } catch (const InvalidArgument& invalid) {
    return CommandError(invalid.field(), invalid.rule(), kExitInvalidInput);
  } catch (const std::exception& other) {
    return CommandError("(internal)", other.what(), kExitInternalError);
  } catch (...) {
    return CommandError("(internal)", "an exception that is no std::exception", kExitInternalError);
  }
}

}  // namespace foid::client
