#include "python/src/in_process_jobs.h"

#include <dlfcn.h>

#include <chrono>
#include <string>
#include <vector>

#include "client/spec_file.h"
#include "core/invalid_argument.h"
#include "core/job/experiment_input_cache.h"
#include "core/job/experiment_units.h"
#include "core/job/job_runner.h"
#include "core/job/job_spec.h"
#include "python/src/python_errors.h"
#include "python/src/python_json.h"

namespace foid::python {
namespace py = pybind11;
using nlohmann::json;

namespace {

// OpenBLAS rounds differently with more than one thread; `foid run` and foidd's workers run it
// with one (client/main.cc), and so does a job here, so the numbers agree to the bit. The
// library is a dependency of this module, loaded RTLD_LOCAL by Python: looked up by name.
void UseOneBlasThread() {
  using SetThreads = void (*)(int);
  for (const char* library : {"libopenblas.so.0", "libblas.so.3"}) {
    void* handle = dlopen(library, RTLD_NOW | RTLD_NOLOAD);
    if (!handle) continue;
    void* symbol = dlsym(handle, "openblas_set_num_threads");
    if (symbol) reinterpret_cast<SetThreads>(symbol)(1);
    dlclose(handle);
    if (symbol) return;
  }
}

bool IsPath(const py::object& spec) {
  return py::isinstance<py::str>(spec) ||
         py::isinstance(spec, py::module_::import("os").attr("PathLike"));
}

// Takes the GIL back for a moment: Ctrl-C becomes KeyboardInterrupt (error_already_set), and
// the caller's progress callback runs.
void BetweenBlocks(const py::object& progress, double done_fraction) {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  if (!progress.is_none()) progress(done_fraction);
}

JobResult RunInBlocks(const JobSpec& spec, const std::string& spec_key, const py::object& progress) {
  // Blocks as foidd would plan them for one worker: one run each, or for the cheap exact
  // recursion enough runs for ≈ 25 ms of work (kExactUnitSamples). A block's JSON output and
  // the merge cost ≈ 0.5 ms each: 8 % of Table 1's CPU time (bench/results.md, "foid from
  // Python"), the price of a Ctrl-C answered within one run. A part of a spread job
  // (placement.part) runs whole, as `foid run` ignores placement.
  const std::vector<JobUnit> units = spec.placement.part
                                         ? std::vector<JobUnit>{JobUnit{}}
                                         : PlanJobUnits(spec, RunsPerUnitByCost(spec, 1));
  if (units.size() == 1) {
    JobResult result = [&] {
      py::gil_scoped_release release;
      return RunJob(spec);
    }();
    BetweenBlocks(progress, 1.0);
    return result;
  }
  ExperimentInputCache inputs(1);  // blocks run in order: one bound's design at a time
  std::vector<json> outputs;
  outputs.reserve(units.size());
  for (const JobUnit& unit : units) {
    {
      py::gil_scoped_release release;
      outputs.push_back(RunJobUnit(spec, unit, inputs, spec_key));
    }
    BetweenBlocks(progress, static_cast<double>(outputs.size()) / static_cast<double>(units.size()));
  }
  py::gil_scoped_release release;
  return MergeJobUnits(spec, outputs);
}

}  // namespace

json SpecDocument(const py::object& spec, const py::object& u, const py::object& y,
                  const py::object& t) {
  json document = IsPath(spec) ? client::LoadSpecFile(py::str(spec).cast<std::string>())
                               : JsonFromPython(spec);
  if (u.is_none() && y.is_none() && t.is_none()) return document;
  for (const auto& [name, array] : {std::pair{"u", &u}, std::pair{"y", &y}})
    Require(!array->is_none(), name, "is required when any of u, y and t is given (an identify job's data)");
  Require(document.is_object(), "(document)", "must be a JSON object");
  Require(!document.contains("data"), "data",
          "give the data either in the spec or as u and y, not both");
  document["data"] = {{"u", JsonFromPython(u, "data.u")}, {"y", JsonFromPython(y, "data.y")}};
  if (!t.is_none()) document["data"]["t"] = JsonFromPython(t, "data.t");
  return document;
}

py::object RunJobFromPython(const py::object& spec, const py::object& u, const py::object& y,
                            const py::object& t, const py::object& progress) {
  return Translated([&] {
    const json document = SpecDocument(spec, u, y, t);
    const JobSpec parsed = ParseJobSpec(document);
    UseOneBlasThread();
    const auto start = std::chrono::steady_clock::now();
    JobResult result = RunInBlocks(parsed, document.dump(), progress);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.timing = JobTiming{seconds, std::nullopt, std::nullopt};  // as `foid run` times it
    const json out = ToJson(result);
    if (!result.Done()) ThrowJobFailed(out);
    return PythonFromJson(out);
  });
}

py::object ModelFromPython(const py::object& spec) {
  return Translated([&] {
    const json document = SpecDocument(spec, py::none(), py::none(), py::none());
    const JobSpec parsed = ParseModelSpec(document);
    const json report = [&] {
      py::gil_scoped_release release;
      return ModelReport(parsed);
    }();
    return PythonFromJson(report);
  });
}

}  // namespace foid::python
