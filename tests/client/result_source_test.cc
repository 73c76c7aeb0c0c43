// The sources of plot, report and export: a result file, or a job id sent to foidd.
#include "client/result_source.h"

#include <fstream>

#include <gtest/gtest.h>

#include "client/exit_codes.h"
#include "tests/support/temp_directory.h"

namespace foid::client {
namespace {

using nlohmann::json;

// Asserts that loading `source` fails with this field, a rule containing `rule_part`, and
// this exit code.
void ExpectRefused(const std::string& source, const std::string& field, const std::string& rule_part,
                   int exit_code, const ConnectionOptions& connection = {}) {
  try {
    LoadResultDocument(source, connection);
    ADD_FAILURE() << source << " was accepted";
  } catch (const ResultSourceError& error) {
    EXPECT_EQ(error.field(), field) << error.what();
    EXPECT_NE(error.rule().find(rule_part), std::string::npos) << error.what();
    EXPECT_EQ(error.exit_code(), exit_code) << error.what();
  }
}

TEST(ResultSource, AFileIsReadAsItsJson) {
  const test_support::TempDirectory folder("foid-result-source");
  const std::string path = folder.File("result.json");
  const json document = {{"kind", "design"}, {"status", "done"}, {"result", {{"c", {1.0, 0.5}}}}};
  std::ofstream(path) << document.dump();
  EXPECT_EQ(LoadResultDocument(path, {}), document);
}

TEST(ResultSource, AFileThatIsNotJsonIsInvalidInput) {
  const test_support::TempDirectory folder("foid-result-source");
  const std::string path = folder.File("broken.json");
  std::ofstream(path) << "{\"kind\": ";
  ExpectRefused(path, "RESULT", "is not JSON", kExitInvalidInput);
}

// A name with a '/' or ending in .json is a file the user meant, not a job id: no daemon is
// asked (the connection's domain has none; asking it would be NoDaemonError).
TEST(ResultSource, AMissingPathIsAMissingFileNotAJobId) {
  ConnectionOptions nobody;
  nobody.domain_id = 199;
  nobody.timeout_s = 0.2;
  ExpectRefused("/nonexistent/result.json", "RESULT", "no such file: /nonexistent/result.json",
                kExitInvalidInput, nobody);
  ExpectRefused("result.json", "RESULT", "no such file: result.json", kExitInvalidInput, nobody);
}

// Anything else is a job id: with no daemon on the domain the caller learns that.
TEST(ResultSource, AJobIdIsAskedOfFoidd) {
  ConnectionOptions nobody;
  nobody.domain_id = 199;
  nobody.timeout_s = 0.2;
  EXPECT_THROW(LoadResultDocument("0123456789abcdef", nobody), NoDaemonError);
}

}  // namespace
}  // namespace foid::client
