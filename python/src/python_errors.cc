#include "python/src/python_errors.h"

#include <new>

#include "client/command_error.h"
#include "client/exit_codes.h"
#include "python/src/python_json.h"

namespace foid::python {
namespace py = pybind11;
using nlohmann::json;
using transport::ReplyStatus;

namespace {

[[noreturn]] void SetAndThrow(const py::object& error_class, const py::object& instance) {
  PyErr_SetObject(error_class.ptr(), instance.ptr());
  throw py::error_already_set();
}

py::object ErrorClass(const char* kind) { return py::module_::import("foid.errors").attr(kind); }

// The class of foid.errors for an exit code of `foid` (python/foid/errors.py gives each its
// code): an error raised here is the one the CLI would have exited with.
const char* ErrorClassOf(int exit_code) {
  switch (exit_code) {
    case client::kExitJobFailed: return "JobFailed";
    case client::kExitInvalidInput: return "SpecError";
    case client::kExitNotFound: return "NotFound";
    case client::kExitNoDaemon: return "NoDaemon";
    case client::kExitNotFinished: return "NotFinished";
    case client::kExitNotPermitted: return "NotPermitted";
    default: return "InternalError";
  }
}

// {"error": {"field", "rule"}} of a reply or a failed result, with placeholders for a body that
// lacks it (the daemon always sends one; whatever else answers might not).
std::pair<std::string, std::string> FieldAndRule(const json& body, const std::string& fallback_rule) {
  const json* error = body.is_object() && body.contains("error") ? &body["error"] : nullptr;
  if (!error || !error->is_object()) return {"(reply)", fallback_rule};
  const auto text = [&](const char* key, const std::string& otherwise) {
    return error->contains(key) && (*error)[key].is_string() ? (*error)[key].get<std::string>() : otherwise;
  };
  return {text("field", "(reply)"), text("rule", fallback_rule)};
}

}  // namespace

void ThrowFoidError(const char* kind, const std::string& field, const std::string& rule) {
  const py::object error_class = ErrorClass(kind);
  SetAndThrow(error_class, error_class(field, rule));
}

void ThrowJobFailed(const json& result) {
  const std::string status = result.is_object() ? result.value("status", "failed") : "failed";
  const auto [field, rule] = FieldAndRule(result, "the job " + status);
  const py::object error_class = ErrorClass("JobFailed");
  SetAndThrow(error_class, error_class(field, rule, status, PythonFromJson(result)));
}

void ThrowForReply(const client::ServiceReply& reply) {
  if (reply.status == ReplyStatus::kJobFailed) ThrowJobFailed(reply.body);
  const auto [field, rule] = FieldAndRule(reply.body, std::string(ToString(reply.status)));
  ThrowFoidError(ErrorClassOf(client::ExitCodeOf(reply.status)), field, rule);
}

void RethrowAsPython(std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const py::error_already_set&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;  // pybind11 raises MemoryError
  } catch (...) {
    // The field, rule and exit code the CLI reports (client/command_error.h).
    const client::CommandError reported = client::CommandErrorOf(std::current_exception());
    ThrowFoidError(ErrorClassOf(reported.exit_code()), reported.field(), reported.rule());
  }
}

}  // namespace foid::python
