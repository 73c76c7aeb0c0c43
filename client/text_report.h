#pragma once

#include <ostream>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/job/job_result.h"

namespace foid::client {

/// Human-readable renderings of what the jobs produce; `--json` prints their JSON instead.
/// Every number shown carries its unit.
void PrintModelReport(const nlohmann::json& report, std::ostream& out);
void PrintJobResult(const JobResult& job, std::ostream& out);

/// "b0 + b1 q^-1 + …" with an optional leading q^-nk.
std::string FormatPolynomial(const std::vector<double>& coefficients, int delay);

}  // namespace foid::client
