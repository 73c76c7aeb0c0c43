#include "python/src/service_client.h"

#include <chrono>
#include <cstdio>

#include "client/final_state.h"
#include "client/query_filter.h"
#include "client/result_fetch.h"
#include "core/invalid_argument.h"
#include "proto/job_event_listener.h"
#include "python/src/in_process_jobs.h"
#include "python/src/python_errors.h"
#include "python/src/python_json.h"

namespace foid::python {
namespace py = pybind11;
using nlohmann::json;
using transport::ReplyStatus;
using Clock = std::chrono::steady_clock;

namespace {

// As `foid wait` (client/service_commands.cc): events are the fast path, the status poll covers
// a daemon restart; between two waits for an event the GIL is taken back for Ctrl-C.
constexpr std::chrono::seconds kStatusPollInterval(5);
constexpr std::chrono::milliseconds kEventWait(500);

client::ConnectionOptions Options(std::optional<int> domain, std::optional<std::string> security,
                                  double timeout_s, std::optional<std::string> daemon) {
  // The CLI's own checks of --domain and --timeout (client/main.cc).
  Require(!domain || (*domain >= 0 && *domain <= 232), "domain",
          "must be a DDS domain id from 0 to 232 (got " + std::to_string(domain.value_or(0)) + ")");
  Require(timeout_s > 0, "timeout", "must be > 0 seconds (got " + FormatValue(timeout_s) + ")");
  client::ConnectionOptions options;
  if (domain) options.domain_id = static_cast<std::uint32_t>(*domain);
  options.timeout_s = timeout_s;
  options.security_folder = security.value_or("");
  options.daemon = daemon.value_or("");
  return options;
}

json OkBody(const client::ServiceReply& reply) {
  if (reply.status != ReplyStatus::kOk) ThrowForReply(reply);
  return reply.body;
}

json PagingBody(const std::optional<std::string>& kind, const std::optional<std::string>& status,
                int limit, int offset, bool parts) {
  json body = json::object();
  if (kind) body["kind"] = *kind;
  if (status) body["status"] = *status;
  body["limit"] = limit;
  body["offset"] = offset;
  if (parts) body["parts"] = true;  // only when asked: a daemon older than the key refuses it
  return body;
}

}  // namespace

ServiceClient::ServiceClient(std::optional<int> domain, std::optional<std::string> security,
                             double timeout_s, std::optional<std::string> daemon) {
  Translated([&] {
    const client::ConnectionOptions options = Options(domain, security, timeout_s, daemon);
    // With the GIL held: the participant is made with CYCLONEDDS_URI set for the call and
    // restored after it (client/client_participant.h), and two threads making a Client each
    // must not interleave those setenv calls.
    connection_ = std::make_shared<client::ServiceConnection>(options);
  });
}

std::shared_ptr<client::ServiceConnection> ServiceClient::Connection() {
  std::lock_guard lock(pointer_mutex_);
  Require(connection_ != nullptr, "client", "is closed");
  return connection_;
}

client::ServiceReply ServiceClient::Call(const std::string& method, const json& body) {
  const std::shared_ptr<client::ServiceConnection> connection = Connection();
  py::gil_scoped_release release;
  std::lock_guard lock(call_mutex_);
  return connection->Call(method, body);
}

client::ServiceReply ServiceClient::FetchResultReply(const std::string& job) {
  const std::shared_ptr<client::ServiceConnection> connection = Connection();
  py::gil_scoped_release release;
  std::lock_guard lock(call_mutex_);
  return client::FetchResult(*connection, job);
}

void ServiceClient::Close() {
  std::shared_ptr<client::ServiceConnection> closing;
  {
    std::lock_guard lock(pointer_mutex_);
    closing.swap(connection_);
  }
  py::gil_scoped_release release;  // leaving the domain waits on Cyclone's threads
  closing.reset();
}

std::string ServiceClient::Description() {
  std::lock_guard lock(pointer_mutex_);
  return connection_ ? connection_->DomainDescription() : std::string("closed");
}

py::object ServiceClient::Health() {
  return Translated([&] { return PythonFromJson(OkBody(Call("health", json::object()))); });
}

std::string ServiceClient::Submit(const py::object& spec, const py::object& u, const py::object& y,
                                  const py::object& t, bool spread, const std::string& request_id) {
  return Translated([&] {
    json document = SpecDocument(spec, u, y, t);
    // As `foid submit --spread`; a placement that is not an object is the daemon's to refuse.
    if (spread && (!document.contains("placement") || document["placement"].is_object()))
      document["placement"]["spread"] = true;
    const std::shared_ptr<client::ServiceConnection> connection = Connection();
    const client::ServiceReply reply = [&] {
      py::gil_scoped_release release;
      std::lock_guard lock(call_mutex_);
      return connection->CallWithText("submit", document.dump(), request_id);
    }();
    return OkBody(reply)["job"].get<std::string>();
  });
}

py::object ServiceClient::Status(const std::string& job) {
  return Translated([&] {
    const client::ServiceReply reply = Call("status", {{"job", job}});
    json body = OkBody(reply);
    body["daemon"] = reply.daemon;
    return PythonFromJson(body);
  });
}

py::object ServiceClient::Wait(const std::string& job, const py::object& progress,
                               std::optional<double> max_wait_s) {
  Translated([&] {
    Require(!max_wait_s || *max_wait_s > 0, "max_wait", "must be > 0 seconds when given");
    const std::shared_ptr<client::ServiceConnection> connection = Connection();
    std::optional<transport::JobEventListener> listener;
    {
      py::gil_scoped_release release;
      listener.emplace(connection->participant(), job);
    }
    const auto give_up = max_wait_s ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                         std::chrono::duration<double>(*max_wait_s))
                                    : Clock::time_point::max();
    std::string state, message;
    double fraction = -1;
    const auto report = [&](double new_fraction, const std::string& new_state,
                            const std::string& new_message) {
      const bool changed = new_fraction != fraction || new_state != state || new_message != message;
      fraction = new_fraction;
      state = new_state;
      message = new_message;
      if (changed && !progress.is_none()) progress(fraction, state, message);
    };
    auto last_status = Clock::now() - kStatusPollInterval;  // due at once
    while (!client::IsFinalState(state)) {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (Clock::now() - last_status >= kStatusPollInterval) {
        const json status = OkBody(Call("status", {{"job", job}}));
        report(status["progress"].get<double>(), status["state"].get<std::string>(),
               status["message"].get<std::string>());
        last_status = Clock::now();
        continue;
      }
      if (Clock::now() >= give_up) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%g", *max_wait_s);
        ThrowFoidError("NotFinished", "max_wait",
                       "job " + job + " is still " + state + " after " + seconds + " s");
      }
      const std::optional<transport::JobEventMessage> event = [&] {
        py::gil_scoped_release release;
        return listener->WaitForEvent(kEventWait);
      }();
      if (event) report(event->progress, event->state, event->message);
    }
    py::gil_scoped_release release;
    listener.reset();  // before `connection` can be the participant's last owner
  });
  return Result(job);
}

py::object ServiceClient::Result(const std::string& job) {
  return Translated([&] {
    client::ServiceReply reply = FetchResultReply(job);
    if (reply.status != ReplyStatus::kOk && reply.status != ReplyStatus::kJobFailed) ThrowForReply(reply);
    // Where it ran, as `foid result` adds it (docs/service.md "Several daemons").
    if (reply.body.is_object() && !reply.daemon.empty()) reply.body["daemon"] = reply.daemon;
    if (reply.status == ReplyStatus::kJobFailed) ThrowJobFailed(reply.body);
    return PythonFromJson(reply.body);
  });
}

py::object ServiceClient::List(const std::optional<std::string>& kind,
                               const std::optional<std::string>& status, int limit, int offset,
                               bool parts) {
  return Translated(
      [&] { return PythonFromJson(OkBody(Call("list", PagingBody(kind, status, limit, offset, parts)))); });
}

py::object ServiceClient::Query(const std::vector<std::string>& where,
                                const std::optional<std::string>& kind,
                                const std::optional<std::string>& status,
                                const std::optional<std::string>& objective, int limit, int offset,
                                bool include_results, bool parts) {
  return Translated([&] {
    json body = client::QueryBodyFromConditions(where);
    body.update(PagingBody(kind, status, limit, offset, parts));  // as `foid query`: options win
    if (objective) body["objective"] = *objective;
    if (include_results) body["include_results"] = true;
    json page = OkBody(Call("query", body));
    // A row whose result did not fit in the page gets it through the paged `result` method
    // (server/query_page.h), as `foid query --results` fetches it.
    if (include_results) {
      for (json& row : page["jobs"]) {
        if (!row.contains("result_omitted")) continue;
        const client::ServiceReply fetched = FetchResultReply(row["job"].get<std::string>());
        if (fetched.status != ReplyStatus::kOk && fetched.status != ReplyStatus::kJobFailed)
          ThrowForReply(fetched);
        row["result"] = fetched.body.contains("result") ? fetched.body["result"] : json(nullptr);
        row.erase("result_omitted");
      }
    }
    return PythonFromJson(page);
  });
}

py::object ServiceClient::Cancel(const std::string& job) {
  return Translated([&] { return PythonFromJson(OkBody(Call("cancel", {{"job", job}}))); });
}

}  // namespace foid::python
