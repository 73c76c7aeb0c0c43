#pragma once

// foid.run and foid.model: a job in this Python process, as `foid run` and `foid model` run
// it (client/main.cc), the spec given as a dict (or a spec file's path) and the result a dict.

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace foid::python {

/// The job's result document as Python (python_json.h), `timing.seconds` set as `foid run`
/// sets it. `spec`: a dict, or a str / os.PathLike naming a spec file (read as `foid run`
/// reads one, data.csv included). `u`, `y`, `t`: None, or the data of an identify job
/// (becoming spec["data"]). `progress`: None, or called with the done fraction (0..1] after
/// each block of Monte-Carlo runs.
///
/// The GIL is released while the job computes. An experiment runs in the blocks foidd splits
/// it into (core/job/experiment_units.h, merged to the same numbers as one piece); between
/// two blocks the GIL is taken back to check for signals, so that Ctrl-C raises
/// KeyboardInterrupt there (in the main thread, where Python handles signals).
/// Raises SpecError for a spec that breaks a rule, JobFailed for a job that ran and failed.
pybind11::object RunJobFromPython(const pybind11::object& spec, const pybind11::object& u,
                                  const pybind11::object& y, const pybind11::object& t,
                                  const pybind11::object& progress);

/// `foid model --json` as a dict: {"model": {"continuous": …, "discrete": …}}.
pybind11::object ModelFromPython(const pybind11::object& spec);

/// The spec document of `spec` (a dict or a spec file's path) with u, y, t as its data.
/// Shared by foid.run and Client.submit.
nlohmann::json SpecDocument(const pybind11::object& spec, const pybind11::object& u,
                            const pybind11::object& y, const pybind11::object& t);

}  // namespace foid::python
