#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace foid::client {

/// A command of foid could not do what it was asked. Carries what the user must read and
/// what a script tests: the field it concerns (an option such as "--security", "foidd", the
/// file or job a result came from), the rule that was broken or what went wrong, and the
/// exit code the command ends with (client/exit_codes.h). Every error the client raises is
/// one of these, so that PrintError (client/error_printer.h) prints each the same way.
class CommandError : public std::runtime_error {
 public:
  CommandError(std::string field, std::string rule, int exit_code);

  const std::string& field() const { return field_; }
  const std::string& rule() const { return rule_; }
  int exit_code() const { return exit_code_; }

 private:
  std::string field_, rule_;
  int exit_code_;
};

/// What foid reports for `error`, as a CommandError: a CommandError as it is; core's
/// InvalidArgument (a spec, data or option that broke a rule) with its field and rule, exit
/// code 2; anything else an internal error, exit code 3, under the field "(internal)". The
/// one mapping of exceptions to field, rule and exit code, for the CLI and the Python module.
CommandError CommandErrorOf(const std::exception_ptr& error);

}  // namespace foid::client
