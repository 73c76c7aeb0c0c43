// The one mapping of the client's exceptions to what foid prints and exits with
// (client/command_error.h), shared by the CLI and the Python module.
#include "client/command_error.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "client/exit_codes.h"
#include "client/result_source.h"
#include "client/service_connection.h"
#include "core/invalid_argument.h"

namespace foid::client {
namespace {

template <class Exception>
CommandError Reported(const Exception& error) {
  return CommandErrorOf(std::make_exception_ptr(error));
}

void ExpectReported(const CommandError& reported, const std::string& field, const std::string& rule,
                    int exit_code) {
  EXPECT_EQ(reported.field(), field);
  EXPECT_EQ(reported.rule(), rule);
  EXPECT_EQ(reported.exit_code(), exit_code);
  EXPECT_EQ(std::string(reported.what()), field + ": " + rule);
}

TEST(CommandErrorOf, KeepsACommandErrorAsItIs) {
  ExpectReported(Reported(CommandError("--max-wait", "job j is still running after 1 s", kExitNotFinished)),
                 "--max-wait", "job j is still running after 1 s", kExitNotFinished);
  ExpectReported(Reported(ResultSourceError("RESULT", "no such file: r.json", kExitInvalidInput)),
                 "RESULT", "no such file: r.json", kExitInvalidInput);
}

TEST(CommandErrorOf, NamesFoiddWhenNoDaemonAnswered) {
  ExpectReported(Reported(NoDaemonError("no foidd answered on DDS domain 7")), "foidd",
                 "no foidd answered on DDS domain 7", kExitNoDaemon);
}

TEST(CommandErrorOf, KeepsTheFieldAndRuleOfABrokenRule) {
  ExpectReported(Reported(InvalidArgument("plant.alpha", "must be > 0 (got -1)")), "plant.alpha",
                 "must be > 0 (got -1)", kExitInvalidInput);
}

TEST(CommandErrorOf, CallsAnythingElseInternal) {
  ExpectReported(Reported(std::runtime_error("dds_create_participant failed")), "(internal)",
                 "dds_create_participant failed", kExitInternalError);
  ExpectReported(CommandErrorOf(std::make_exception_ptr(42)), "(internal)",
                 "an exception that is no std::exception", kExitInternalError);
}

}  // namespace
}  // namespace foid::client
