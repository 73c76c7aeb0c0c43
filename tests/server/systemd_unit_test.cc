// deploy/systemd/foidd.service passes `systemd-analyze verify` (with ExecStart pointed at the
// foidd under test, which verify requires to exist): no error and no warning.

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"
#include "tests/support/required_tool.h"
#include "tests/support/temp_directory.h"

namespace foid::testing {
namespace {

TEST(SystemdUnitTest, VerifiesCleanly) {
  if (!test_support::HaveProgram("systemd-analyze"))
    return test_support::SkipOrFailWithoutTool("systemd-analyze", "Debian's systemd package");
  std::ifstream installed(FOID_SYSTEMD_UNIT);
  std::stringstream text;
  text << installed.rdbuf();
  std::string unit = text.str();
  const std::string installed_foidd = "/usr/local/bin/foidd";
  const std::size_t at = unit.find("ExecStart=" + installed_foidd);
  ASSERT_NE(at, std::string::npos) << "ExecStart does not run " << installed_foidd;
  unit.replace(at + 10, installed_foidd.size(), FOIDD);
  test_support::TempDirectory folder("foidd-unit");
  const std::string path = folder.File("foidd.service");
  std::ofstream(path) << unit;
  const ProgramRun run = RunProgram({"/bin/sh", "-c", "systemd-analyze verify '" + path + "' 2>&1"});
  EXPECT_EQ(run.exit_code, 0) << run.out;
  EXPECT_EQ(run.out, "") << "systemd-analyze warns";
}

}  // namespace
}  // namespace foid::testing
