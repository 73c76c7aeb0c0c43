#pragma once

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace foid {

/// examples/NAME parsed (FOID_EXAMPLES is the examples folder, set by tests/CMakeLists.txt).
inline nlohmann::json ReadExampleSpec(const std::string& name) {
  std::ifstream file(std::string(FOID_EXAMPLES) + "/" + name);
  return nlohmann::json::parse(file);
}

}  // namespace foid
