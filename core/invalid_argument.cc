#include "core/invalid_argument.h"

#include <cmath>
#include <cstdio>

namespace foid {

InvalidArgument::InvalidArgument(std::string field, std::string rule)
    : std::invalid_argument(field + ": " + rule), field_(std::move(field)), rule_(std::move(rule)) {}

void Require(bool condition, const std::string& field, const std::string& rule) {
  if (!condition) throw InvalidArgument(field, rule);
}

void RequireFinite(double value, const std::string& field) {
  Require(std::isfinite(value), field, "must be a finite number (got " + FormatValue(value) + ")");
}

std::string FormatValue(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

}  // namespace foid
