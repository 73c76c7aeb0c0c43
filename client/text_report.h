#pragma once

#include <ostream>

#include <nlohmann/json.hpp>

namespace foid::client {

/// Human-readable renderings of the JSON the jobs produce; `--json` prints the JSON itself.
/// Every number shown carries its unit.
void PrintModelReport(const nlohmann::json& report, std::ostream& out);
void PrintJobResult(const nlohmann::json& result, std::ostream& out);

/// "b0 + b1 q^-1 + …" with an optional leading q^-nk.
std::string FormatPolynomial(const std::vector<double>& coefficients, int delay);

}  // namespace foid::client
