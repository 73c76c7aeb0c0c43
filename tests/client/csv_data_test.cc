#include "client/csv_data.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "tests/support/temp_directory.h"

namespace foid::client {
namespace {

// A file in this test process's folder (removed when the process ends).
std::string WriteFile(const std::string& name, const std::string& text) {
  static const test_support::TempDirectory folder("foid-csv-test");
  const std::string path = folder.File(name);
  std::ofstream(path) << text;
  return path;
}

std::string RuleOf(const std::string& text) {
  try {
    ReadInputOutputCsv(WriteFile("bad.csv", text));
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "data.csv");
    return error.rule();
  }
  return "";
}

TEST(ReadInputOutputCsv, ReadsColumnsByName) {
  const InputOutputData data = ReadInputOutputCsv(WriteFile("ok.csv", "t, y ,u\n0,1.5,2\n\n0.05,-3e-2,4\n"));
  EXPECT_EQ(data.u, (std::vector<double>{2.0, 4.0}));
  EXPECT_EQ(data.y, (std::vector<double>{1.5, -0.03}));
}

TEST(ReadInputOutputCsv, RoundTripsWhatItWrites) {
  const std::string path = WriteFile("round.csv", "");
  WriteInputOutputCsv(path, {0.0, 0.05}, {0.1234567890123456, 2.0}, {-1.0 / 3.0, 4.0});
  const InputOutputData data = ReadInputOutputCsv(path);
  EXPECT_EQ(data.u[0], 0.1234567890123456);
  EXPECT_EQ(data.y[0], -1.0 / 3.0);
}

TEST(ReadInputOutputCsv, NamesTheLineOfTheFirstProblem) {
  EXPECT_NE(RuleOf("u,y\n1,2\n3,nan\n").find(":3: \"nan\" is not a finite number"), std::string::npos);
  EXPECT_NE(RuleOf("u,y\n1,2\n3\n").find(":3: the row has 1 columns"), std::string::npos);
  EXPECT_NE(RuleOf("a,b\n1,2\n").find("must name the columns u and y"), std::string::npos);
  EXPECT_NE(RuleOf("u,y\n").find("no samples"), std::string::npos);
  EXPECT_NE(RuleOf("").find("is empty"), std::string::npos);
  EXPECT_NE(RuleOf("u,y\n1,2x\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(RuleOf("u,y\n1,inf\n").find("not a finite number"), std::string::npos);
  EXPECT_THROW(ReadInputOutputCsv("/nonexistent/foid.csv"), InvalidArgument);
}

}  // namespace
}  // namespace foid::client
