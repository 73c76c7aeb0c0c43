#pragma once

// foid's C++ errors as the exceptions of foid.errors, one class per exit code of the CLI
// (client/exit_codes.h): a C++ exception by the field, rule and exit code the CLI reports for
// it (client::CommandErrorOf), a reply of foidd by its status (client::ExitCodeOf), a failed
// job as JobFailed with its result.

#include <exception>
#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "client/service_connection.h"

namespace foid::python {

/// Sets the Python error `kind` (a class of foid.errors) with field and rule, and throws
/// pybind11::error_already_set. Needs the GIL.
[[noreturn]] void ThrowFoidError(const char* kind, const std::string& field, const std::string& rule);

/// JobFailed for a result document whose status is not "done": its error, status and the
/// document itself (numpy arrays and all).
[[noreturn]] void ThrowJobFailed(const nlohmann::json& result);

/// The error of a reply whose status is not kOk (kJobFailed carries a result: JobFailed).
[[noreturn]] void ThrowForReply(const client::ServiceReply& reply);

/// The exception in flight (std::current_exception) as a foid.errors exception; a Python
/// error already set (error_already_set) and std::bad_alloc pass through unchanged.
[[noreturn]] void RethrowAsPython(std::exception_ptr error);

/// Runs `call`, translating what it throws by RethrowAsPython. Needs the GIL when it returns
/// or throws; `call` may release it.
template <class Call>
decltype(auto) Translated(Call&& call) {
  try {
    return call();
  } catch (...) {
    RethrowAsPython(std::current_exception());
  }
}

}  // namespace foid::python
