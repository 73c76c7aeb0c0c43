// The helpers of tests/support that decide whether a test waits, skips or fails.
#include <stdlib.h>

#include <chrono>
#include <optional>
#include <string>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "tests/support/required_tool.h"
#include "tests/support/wait_until.h"

namespace foid::test_support {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

TEST(WaitUntil, ReturnsAtTheFirstTrueAnswer) {
  int calls = 0;
  EXPECT_TRUE(WaitUntil(Clock::time_point::max(), [&] { return ++calls == 3; }, milliseconds(0)));
  EXPECT_EQ(calls, 3);
}

TEST(WaitUntil, AsksOnceAndAnswersFalseWhenTheDeadlineHasPassed) {
  int calls = 0;
  EXPECT_FALSE(WaitUntil(Clock::now() - milliseconds(1), [&] {
    ++calls;
    return false;
  }));
  EXPECT_EQ(calls, 1);
}

// Sets CI for the scope of one test, and restores what it was.
class CiVariable {
 public:
  explicit CiVariable(const char* value) {
    if (const char* old = getenv("CI")) old_ = old;
    if (value != nullptr) {
      setenv("CI", value, 1);
    } else {
      unsetenv("CI");
    }
  }
  ~CiVariable() {
    if (old_) {
      setenv("CI", old_->c_str(), 1);
    } else {
      unsetenv("CI");
    }
  }
  CiVariable(const CiVariable&) = delete;
  CiVariable& operator=(const CiVariable&) = delete;

 private:
  std::optional<std::string> old_;
};

// What SkipOrFailWithoutTool records, intercepted so that this test itself neither skips nor fails.
::testing::TestPartResult RecordedWithoutTool() {
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    SkipOrFailWithoutTool("gnuplot", "not installed (Debian: gnuplot-nox)");
  }
  EXPECT_EQ(results.size(), 1);
  return results.GetTestPartResult(0);
}

TEST(SkipOrFailWithoutTool, SkipsWithTheReasonOutsideCi) {
  for (const char* value : {static_cast<const char*>(nullptr), "false", ""}) {
    SCOPED_TRACE(value == nullptr ? "CI unset" : std::string("CI=") + value);
    const CiVariable ci(value);
    EXPECT_FALSE(RunningInCi());
    const ::testing::TestPartResult result = RecordedWithoutTool();
    EXPECT_TRUE(result.skipped());
    EXPECT_NE(std::string(result.message()).find("gnuplot: not installed (Debian: gnuplot-nox)"),
              std::string::npos)
        << result.message();
  }
}

TEST(SkipOrFailWithoutTool, FailsUnderCi) {
  const CiVariable ci("true");
  EXPECT_TRUE(RunningInCi());
  const ::testing::TestPartResult result = RecordedWithoutTool();
  EXPECT_TRUE(result.fatally_failed());
  EXPECT_NE(std::string(result.message()).find("gnuplot-nox"), std::string::npos)
      << result.message();
}

TEST(HaveProgram, FindsAProgramOnPathAndNotAMissingOne) {
  EXPECT_TRUE(HaveProgram("sh"));
  EXPECT_FALSE(HaveProgram("foid-no-such-program"));
}

}  // namespace
}  // namespace foid::test_support
