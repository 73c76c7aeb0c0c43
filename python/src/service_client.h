#pragma once

// foid.Client: the service (foidd over Cyclone DDS) from Python, on the client library the
// `foid` command line uses (client/service_connection.h, client/result_fetch.h): the same
// discovery, the same daemon choice, the same request-reply, DDS Security identities included.

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "client/service_connection.h"

namespace foid::python {

class ServiceClient {
 public:
  /// `domain`: None for CYCLONEDDS_URI's (0 unless it sets one), else 0..232. `security`: None
  /// or a DDS Security identity folder (`foid security init|add-client`). `timeout_s`: for
  /// finding foidd and for each call. `daemon`: submit to this daemon id (None: the least
  /// loaded live one).
  ServiceClient(std::optional<int> domain, std::optional<std::string> security, double timeout_s,
                std::optional<std::string> daemon);

  pybind11::object Health();
  std::string Submit(const pybind11::object& spec, const pybind11::object& u,
                     const pybind11::object& y, const pybind11::object& t, bool spread,
                     const std::string& request_id);
  pybind11::object Status(const std::string& job);
  /// Follows the job's events (and its status every 5 s, as `foid wait`) until it ends; calls
  /// `progress(fraction, state, message)` on each change; returns Result(job). Raises
  /// NotFinished after `max_wait_s` seconds when given.
  pybind11::object Wait(const std::string& job, const pybind11::object& progress,
                        std::optional<double> max_wait_s);
  /// The finished job's result (every page of a large one); JobFailed if it failed or was
  /// cancelled, NotFinished while it runs, NotFound for an unknown id.
  pybind11::object Result(const std::string& job);
  pybind11::object List(const std::optional<std::string>& kind, const std::optional<std::string>& status,
                        int limit, int offset, bool parts);
  pybind11::object Query(const std::vector<std::string>& where, const std::optional<std::string>& kind,
                         const std::optional<std::string>& status,
                         const std::optional<std::string>& objective, int limit, int offset,
                         bool include_results, bool parts);
  pybind11::object Cancel(const std::string& job);
  /// Leaves the DDS domain; later calls raise InternalError. Called by `with` and on deletion.
  void Close();
  std::string Description();

 private:
  // The connection of this client for one call, the GIL released while it runs; one call at a
  // time (ServiceConnection is one thread's), so threads sharing a Client take turns.
  client::ServiceReply Call(const std::string& method, const nlohmann::json& body);
  client::ServiceReply FetchResultReply(const std::string& job);
  std::shared_ptr<client::ServiceConnection> Connection();

  // pointer_mutex_ guards connection_ and is held only to copy or swap it, so a thread that
  // holds the GIL never waits long on it; call_mutex_ is held for a call and taken only with
  // the GIL released.
  std::mutex pointer_mutex_;
  std::mutex call_mutex_;
  // Shared with a Wait in progress, whose event reader must not outlive the participant
  // when another thread closes the client.
  std::shared_ptr<client::ServiceConnection> connection_;
};

}  // namespace foid::python
