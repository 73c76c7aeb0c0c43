#include "client/number_text.h"

#include <cstdio>

namespace foid::client {

std::string NumberText(double value, const char* format) {
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string NumberText(const std::optional<double>& value, const char* format) {
  return value ? NumberText(*value, format) : "-";
}

std::string PercentText(const std::optional<double>& share) {
  return share ? NumberText(*share * 100.0, "%.1f") + " %" : "-";
}

}  // namespace foid::client
