#pragma once

#include <optional>
#include <string>

namespace foid::client {

/// A number as the text reports print it: `format` is a printf conversion for one double
/// ("%.6g" unless a column needs another).
std::string NumberText(double value, const char* format = "%.6g");

/// As NumberText, or "-" where the result holds no value (null in the JSON).
std::string NumberText(const std::optional<double>& value, const char* format = "%.6g");

/// A share in [0, 1] as a percentage with one decimal, "12.5 %", or "-" if absent.
std::string PercentText(const std::optional<double>& share);

}  // namespace foid::client
