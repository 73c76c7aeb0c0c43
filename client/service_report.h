#pragma once

#include <ostream>

#include <nlohmann/json.hpp>

namespace foid::client {

/// Text renderings of the daemon's replies; `--json` prints the replies themselves. Times are
/// UTC, numbers carry units.
void PrintJobStatus(const nlohmann::json& status, std::ostream& out);
/// A table of jobs (list and query replies), with the paging line under it.
void PrintJobTable(const nlohmann::json& page, std::ostream& out);
void PrintHealth(const nlohmann::json& health, std::ostream& out);

}  // namespace foid::client
