#include "tests/support/required_tool.h"

#include <cstdlib>
#include <string_view>

#include <gtest/gtest.h>

namespace foid::test_support {

bool HaveProgram(const std::string& program) {
  return std::system(("command -v '" + program + "' >/dev/null 2>&1").c_str()) == 0;
}

bool RunningInCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string_view(ci) == "true";
}

void SkipOrFailWithoutTool(const std::string& tool, const std::string& reason) {
  if (RunningInCi()) {
    GTEST_FAIL() << tool << ": " << reason << " (CI=true: CI must run this test, not skip it)";
  }
  GTEST_SKIP() << tool << ": " << reason;
}

}  // namespace foid::test_support
