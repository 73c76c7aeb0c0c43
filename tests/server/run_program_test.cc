// RunProgram, the harness's way to run foid's programs: a program over its time limit is
// killed with its threads' stacks in the output, so a stalled test fails and says where.

#include <gtest/gtest.h>

#include <chrono>

#include "tests/server/daemon_harness.h"

namespace foid::testing {
namespace {

TEST(RunProgram, CapturesTheOutputAndTheExitCode) {
  const ProgramRun run = RunProgram({"/bin/sh", "-c", "echo captured; exit 3"});
  EXPECT_EQ(run.out, "captured\n");
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_FALSE(run.timed_out);
}

TEST(RunProgram, AProgramWithinItsLimitRunsToTheEnd) {
  const ProgramRun run =
      RunProgram({"/bin/sh", "-c", "echo done"}, std::chrono::seconds(60), {});
  EXPECT_EQ(run.out, "done\n");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_FALSE(run.timed_out);
}

TEST(RunProgram, AProgramOverItsLimitIsKilledWithItsStacks) {
  const ProgramRun run = RunProgram({"/bin/sleep", "600"}, std::chrono::milliseconds(300), {});
  EXPECT_TRUE(run.timed_out);
  EXPECT_EQ(run.exit_code, 128 + 9);  // SIGKILL
  EXPECT_NE(run.out.find("--- threads of process"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("#0"), std::string::npos) << run.out;  // gdb's innermost frame
}

}  // namespace
}  // namespace foid::testing
