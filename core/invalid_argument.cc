#include "core/invalid_argument.h"

#include <cmath>
#include <cstdio>

namespace foid {

InvalidArgument::InvalidArgument(std::string field, std::string rule)
    : std::invalid_argument(field + ": " + rule), field_(std::move(field)), rule_(std::move(rule)) {}

void Require(bool condition, const std::string& field, const std::string& rule) {
  if (!condition) throw InvalidArgument(field, rule);
}

// The message is built only on failure: this runs for every sample of a 10^7-sample array.
void RequireFinite(double value, const std::string& field) {
  if (!std::isfinite(value))
    throw InvalidArgument(field, "must be a finite number (got " + FormatValue(value) + ")");
}

std::string FormatValue(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

}  // namespace foid
