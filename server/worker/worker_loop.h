#pragma once

#include <string>
#include <string_view>

#include "core/job/experiment_input_cache.h"

namespace foid::server {

// The worker side of the supervisor protocol (frame.h). A task frame is the JSON text
//   {"spec": <job spec>, "unit": <JobUnit>}
// and each task gets exactly one result frame:
//   {"output": <RunJobUnit's JSON>, "seconds": <wall time of parse + run>}
//   {"error": {"field", "rule"}, "class": "invalid"}   the task, spec or unit breaks a rule
//   {"error": {"field": "worker", "rule": <what()>}, "class": "internal"}   anything else

/// Runs one task frame and returns its result frame. Never throws. An experiment unit takes its
/// bound's designed input from `inputs` if an earlier task of the same spec designed it.
std::string RunWorkerTask(std::string_view task_json, ExperimentInputCache& inputs);

/// Reads task frames from `in_fd` and writes one result frame per task to `out_fd` until
/// `in_fd` reaches EOF. Returns the process exit status: 0 after EOF, 1 if the task stream
/// broke the frame format or a result could not be written (reason on stderr).
int RunWorkerLoop(int in_fd, int out_fd);

}  // namespace foid::server
