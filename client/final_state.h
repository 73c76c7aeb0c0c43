#pragma once

#include <string_view>

namespace foid::client {

/// Whether a job's state as foidd sends it (a status reply's or a job event's "state") is
/// final: it names how the job ended (JobStatus, core/job/result_enums.h: done, failed,
/// cancelled), where queued and running do not. `foid wait` and foid.Client.wait stop on it.
bool IsFinalState(std::string_view state);

}  // namespace foid::client
