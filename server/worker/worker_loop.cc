#include "server/worker/worker_loop.h"

#include <chrono>
#include <exception>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/invalid_argument.h"
#include "core/job/experiment_input_cache.h"
#include "core/job/experiment_units.h"
#include "core/job/job_spec.h"
#include "core/job/json_text.h"
#include "server/log/logger.h"
#include "server/worker/frame.h"
#include "server/worker/memory_limit.h"

namespace foid::server {
namespace {

using nlohmann::json;

json ErrorResult(const std::string& field, const std::string& rule, const char* error_class) {
  json result = ErrorDocument(field, rule);
  result["class"] = error_class;
  return result;
}

json RunTask(std::string_view task_json, ExperimentInputCache& inputs) {
  const auto start = std::chrono::steady_clock::now();
  const json task = json::parse(task_json.begin(), task_json.end(), nullptr, false);
  Require(!task.is_discarded(), "task", "must be valid JSON");
  Require(task.is_object(), "task", "must be a JSON object {spec, unit}");
  for (const auto& [key, value] : task.items()) {
    Require(key == "spec" || key == "unit", "task." + key, "is not a task field (spec, unit)");
  }
  Require(task.contains("spec"), "task.spec", "is required");
  Require(task.contains("unit"), "task.unit", "is required");
  const JobSpec spec = ParseJobSpec(task["spec"]);
  const JobUnit unit = JobUnitFromJson(task["unit"]);
  json output = RunJobUnit(spec, unit, inputs, task["spec"].dump());
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  return {{"output", std::move(output)}, {"seconds", seconds.count()}};
}

}  // namespace

std::string RunWorkerTask(std::string_view task_json, ExperimentInputCache& inputs) {
  // Every failure becomes a result; the worker lives on for the next task.
  try {
    try {
      return DumpJson(RunTask(task_json, inputs));
    } catch (const InvalidArgument& error) {
      return DumpJson(ErrorResult(error.field(), error.rule(), "invalid"));
    } catch (const std::exception& error) {
      return DumpJson(ErrorResult("worker", error.what(), "internal"));
    } catch (...) {
      return DumpJson(ErrorResult("worker", "unknown exception", "internal"));
    }
  } catch (...) {
    // Only running out of memory while encoding lands here (DumpJson replaces bad UTF-8).
    return R"({"error":{"field":"worker","rule":"the result could not be encoded"},)"
           R"("class":"internal"})";
  }
}

int RunWorkerLoop(int in_fd, int out_fd) {
  try {
    // The units of one experiment bound follow each other: they share its designed input.
    ExperimentInputCache inputs;
    while (const std::optional<std::string> task = ReadFrame(in_fd)) {
      WriteFrame(out_fd, RunWorkerTask(*task, inputs));
      EndTaskUnderMemoryLimit();
    }
    return 0;
  } catch (const std::exception& error) {
    Log(LogLevel::kError, "frame_stream_broken", error.what(), {{"error", error.what()}});
    return 1;
  }
}

}  // namespace foid::server
