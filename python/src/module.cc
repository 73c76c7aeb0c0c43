// foid._foid: the extension module behind the Python package foid (python/foid/__init__.py
// re-exports it). It translates Python values and calls to the C++ client and core, as the
// `foid` command line does (client/main.cc); it holds no numerics of its own.

#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "client/foid_version.h"
#include "python/src/in_process_jobs.h"
#include "python/src/service_client.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

constexpr const char* kRunDoc = R"doc(Run a job in this process, as ``foid run spec.json --json``
does, and return its result.

spec -- a dict in the JSON contract of ``foid run`` (docs/job-spec.md), or the path of a spec
    file. Arrays may be lists or numpy arrays. It holds:
      kind            "simulate" | "identify" | "design" | "experiment" | "advise" | "campaign"
      plant           {"gain": k, "time_constant": T, "alpha": a} for k/(T s^a + 1),
                      or {"num": [[coef, order], ...], "den": [[coef, order], ...]}
      model_ora       {"band": [w_b, w_h] rad/s, "pairs": N, "method": "oustaloup"|"refined"}
      plant_ora       the same for the simulated plant (simulate, experiment, advise)
      sampling_time   Ts in s (default 0.05); samples: N (default 500)
      noise_variance  variance of the white output noise, (output units)^2 (default 0)
      input           simulate: {"samples": [...]} or {"type": "white"|"prbs"|"step"|
                      "multisine"|"binary", "power": P, "seed": S, ...}
      simulation      {"method": "cvode"|"arkode"|"exact", "relative_tolerance", ...}
      data            identify: {"u": [...], "y": [...], "t": [...]} (or pass u=, y=)
      model           {"free": "all"|"numerator"|"denominator"|[indices of theta]},
                      identify: "structure": {"nb", "nf", "nk"}
      identification  {"max_iterations", "tolerance", "warm_up_samples", "preprocess",
                      "estimate": ["gain", "time_constant", "alpha"]}
      design          {"objective": "A"|"D"|"E"|"min-power", "fir_length": m,
                      "power_bound": P, "application": {...}, "signal": {...}, ...}
      experiment      {"runs": R, "seed": S, "power_bounds": [P, ...], "mode": ...}
      advise          {"max_pairs", "input_power"}
u, y, t -- an identify job's data as arrays (spec["data"] then must be absent).
progress -- None, or called as progress(fraction) after each block of Monte-Carlo runs.

Returns the result document of docs/results.md as a dict ("kind", "status", "timing",
"result": {...}), every numeric array in it a numpy array (float64, or int64 for arrays of
whole numbers such as model.free); the numbers are those of ``foid run`` to the last bit.

Raises SpecError (.field, .rule) for a spec that breaks a rule, JobFailed (.error, .result)
for a job that ran and failed. The GIL is released while the job runs; Ctrl-C raises
KeyboardInterrupt between two blocks of Monte-Carlo runs of an experiment.
)doc";

constexpr const char* kModelDoc = R"doc(The models of a spec's plant, as ``foid model spec.json --json``:
{"model": {"continuous": {num, den, poles, zeros, states}, "discrete": {b, f, nk, ts, dc_gain}}}. Only plant,
model_ora and sampling_time are read (other fields of a job spec are accepted). spec is a dict
or a spec file's path; raises SpecError.
)doc";

constexpr const char* kClientDoc = R"doc(A connection to the foid service (foidd over Cyclone DDS),
as the ``foid`` service commands make it: domain is the DDS domain id (None: CYCLONEDDS_URI's, else 0), security a DDS Security
identity folder (``foid security init|add-client``), timeout the seconds to find foidd and
for each call, daemon the id of the daemon to submit to (None: the least loaded live one).
Cyclone DDS reads CYCLONEDDS_URI when the first client is made. One Client may be shared by
threads (their calls take turns); use one DDS Security identity per process. Closes on
``close()``, at the end of a ``with`` block, or when deleted.

Raises NoDaemon when no foidd answers, NotPermitted when the identity's role forbids a call
(a viewer's submit or cancel), SpecError for a spec foidd refuses, NotFound for an unknown job,
NotFinished for the result of a job that has not ended, JobFailed for the result of a job
that failed or was cancelled.
)doc";

std::vector<std::string> Conditions(const py::object& where) {
  if (where.is_none()) return {};
  if (py::isinstance<py::str>(where)) return {where.cast<std::string>()};
  return where.cast<std::vector<std::string>>();
}

}  // namespace

PYBIND11_MODULE(_foid, module) {
  module.doc() = "foid's C++ core and client, for the Python package foid (docs/python.md).";
  module.attr("__version__") = FOID_VERSION;

  module.def("run", &foid::python::RunJobFromPython, kRunDoc, "spec"_a, py::kw_only(),
             "u"_a = py::none(), "y"_a = py::none(), "t"_a = py::none(),
             "progress"_a = py::none());
  module.def("model", &foid::python::ModelFromPython, kModelDoc, "spec"_a);

  using foid::python::ServiceClient;
  py::class_<ServiceClient>(module, "Client", kClientDoc)
      .def(py::init<std::optional<int>, std::optional<std::string>, double, std::optional<std::string>>(),
           "domain"_a = py::none(), "security"_a = py::none(), "timeout"_a = 10.0,
           "daemon"_a = py::none())
      .def("health", &ServiceClient::Health,
           "foidd's health, as `foid health --json` (merged over live daemons).")
      .def("submit", &ServiceClient::Submit,
           "Submit a job (a spec dict or a spec file's path, as foid.run takes it) and return its id.\n"
           "spread: share an experiment's units with the other live daemons (`foid submit --spread`).\n"
           "request_id: resend an earlier submit idempotently (empty: a fresh id).",
           "spec"_a, py::kw_only(), "u"_a = py::none(), "y"_a = py::none(), "t"_a = py::none(),
           "spread"_a = false, "request_id"_a = "")
      .def("status", &ServiceClient::Status,
           "The job's state, progress (0..1) and message, and the daemon holding it.",
           "job"_a)
      .def("wait", &ServiceClient::Wait,
           "Wait until the job ends and return its result (as Client.result). progress: None, or\n"
           "called as progress(fraction, state, message) on each change. max_wait: seconds, then\n"
           "NotFinished. Ctrl-C raises KeyboardInterrupt (the job keeps running: cancel it).",
           "job"_a, py::kw_only(), "progress"_a = py::none(), "max_wait"_a = py::none())
      .def("result", &ServiceClient::Result,
           "The finished job's result document (numpy arrays, as foid.run returns it, plus \"job\"\n"
           "and \"daemon\"); JobFailed if it failed or was cancelled, NotFinished while it runs.",
           "job"_a)
      .def("list", &ServiceClient::List,
           "The stored jobs, newest first: {\"jobs\": [...], \"total\": n}, as `foid list --json`.",
           py::kw_only(), "kind"_a = py::none(), "status"_a = py::none(), "limit"_a = 20,
           "offset"_a = 0, "parts"_a = false)
      .def("query",
           [](ServiceClient& client, const py::object& where, const std::optional<std::string>& kind,
              const std::optional<std::string>& status, const std::optional<std::string>& objective,
              int limit, int offset, bool include_results, bool parts) {
             return client.Query(Conditions(where), kind, status, objective, limit, offset,
                                 include_results, parts);
           },
           "Jobs by their spec and outcome, as `foid query --json`: where is a condition or a list\n"
           "of them, KEY OP VALUE with OP one of = >= <= > < (\"alpha>=0.8\", \"kind=experiment\",\n"
           "\"created>=2026-12-01\"); include_results adds each job's result.",
           "where"_a = py::none(), py::kw_only(), "kind"_a = py::none(), "status"_a = py::none(),
           "objective"_a = py::none(), "limit"_a = 20, "offset"_a = 0, "include_results"_a = false,
           "parts"_a = false)
      .def("cancel", &ServiceClient::Cancel,
           "Cancel the job: {\"cancelled\": bool, \"state\": ...}, cancelled False for a job that\n"
           "had already ended.",
           "job"_a)
      .def("close", &ServiceClient::Close, "Leave the DDS domain; later calls raise.")
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [](ServiceClient& client, const py::args&) { client.Close(); })
      .def("__repr__", [](ServiceClient& client) {
        return "<foid.Client on " + client.Description() + ">";
      });
}
