#include "python/src/python_errors.h"

#include <new>

#include "core/invalid_argument.h"
#include "proto/participant.h"
#include "proto/request_client.h"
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
  const auto [field, rule] = FieldAndRule(reply.body, std::string(ToString(reply.status)));
  switch (reply.status) {
    case ReplyStatus::kJobFailed: ThrowJobFailed(reply.body);
    case ReplyStatus::kInvalidRequest: ThrowFoidError("SpecError", field, rule);
    case ReplyStatus::kNotFound: ThrowFoidError("NotFound", field, rule);
    case ReplyStatus::kUnavailable: ThrowFoidError("NotFinished", field, rule);
    case ReplyStatus::kNotPermitted: ThrowFoidError("NotPermitted", field, rule);
    case ReplyStatus::kOk:
    case ReplyStatus::kInternalError: break;
  }
  ThrowFoidError("InternalError", field, rule);
}

void RethrowAsPython(std::exception_ptr error) {
  // The same fields the CLI names for each (client/main.cc).
  try {
    std::rethrow_exception(error);
  } catch (const py::error_already_set&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;  // pybind11 raises MemoryError
  } catch (const InvalidArgument& invalid) {
    ThrowFoidError("SpecError", invalid.field(), invalid.rule());
  } catch (const client::NoDaemonError& no_daemon) {
    ThrowFoidError("NoDaemon", "foidd", no_daemon.what());
  } catch (const transport::NotPermittedError& forbidden) {
    ThrowFoidError("NotPermitted", "permissions", forbidden.what());
  } catch (const transport::SecurityConfigError& security) {
    ThrowFoidError("SpecError", "security", security.what());
  } catch (const std::exception& other) {
    ThrowFoidError("InternalError", "(internal)", other.what());
  }
}

}  // namespace foid::python
