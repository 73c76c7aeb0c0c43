// foid's text output, line by line, for results run in-process: the parameters named as
// everywhere else (b0, b1, f1, with the θ position where the table has room), the objective
// named, columns aligned as a terminal shows them, and counts in the right number.

#include "client/text_report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/job/job_runner.h"
#include "core/job/job_spec.h"
#include "tests/client/plot/small_identification.h"

namespace foid::client {
namespace {

using nlohmann::json;

std::vector<std::string> Lines(const json& result) {
  std::ostringstream text;
  PrintJobResult(JobResultFromJson(result), text);
  std::vector<std::string> lines;
  std::istringstream in(text.str());
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Where `part` starts in `line`, in terminal columns (UTF-8 continuation bytes and
// combining marks take none).
std::size_t Column(const std::string& line, const std::string& part) {
  const std::size_t at = line.find(part);
  EXPECT_NE(at, std::string::npos) << part << " in " << line;
  std::size_t column = 0;
  for (std::size_t k = 0; k < at; ++k) {
    const unsigned char byte = static_cast<unsigned char>(line[k]);
    column += (byte & 0xC0) != 0x80 && byte != 0xCC && byte != 0xCD;
  }
  return column;
}

json RunSpec(const std::string& spec) { return RunJobJson(ParseJobSpec(json::parse(spec))); }

const char* const kModel = R"("plant": {"gain": 1.0, "time_constant": 1.0, "alpha": 1.1},
    "model_ora": {"band": [0.1, 100.0], "pairs": 1}, "sampling_time": 0.05)";

TEST(TextReport, IdentifyTableNamesEachParameterByItsThetaPositionAndCoefficient) {
  const std::vector<std::string> lines = Lines(testing::SmallIdentificationResult());
  const json& estimate = testing::SmallIdentificationResult()["result"]["estimate"];
  ASSERT_GE(lines.size(), 7u);
  EXPECT_EQ(lines[2], "OE identification: converged after 1 iteration");
  EXPECT_EQ(lines[3], "  parameter      nominal θ0     estimate θ̂      std. dev.");
  // Each value's right edge under its header's (both lines exact: 14 columns per number).
  char b0[160];
  std::snprintf(b0, sizeof b0, "  θ1 (b0)    %14.6g %14.6g %14.3g", testing::SmallIdentificationResult()["result"]["model"]["theta0"][0].get<double>(),
                estimate["theta"][0].get<double>(), estimate["standard_deviation"][0].get<double>());
  EXPECT_EQ(lines[4], b0);
  EXPECT_EQ(lines[5].substr(0, 13), "  θ2 (b1)   ");  // θ takes two bytes
  EXPECT_EQ(lines[6], "  θ3 (f1)         -0.939715      -0.939715        (fixed)");
  EXPECT_EQ(Column(lines[3], "std. dev.") + 9, Column(lines[6], "(fixed)") + 7);
}

TEST(TextReport, DesignSaysWhatItsObjectiveValueIs) {
  const char* const objectives[][2] = {{"A", "  objective: tr M⁻¹/N (A-optimal, minimized) = "},
                                       {"D", "  objective: log det M (D-optimal, maximized) = "},
                                       {"E", "  objective: λmin M (E-optimal, maximized) = "}};
  for (const auto& [objective, line] : objectives) {
    const json result = RunSpec(std::string(R"({"kind": "design", )") + kModel +
                            R"(, "samples": 300, "noise_variance": 0.1, "model": {"free": "all"},
                                "design": {"objective": ")" + objective + R"(", "fir_length": 10, "power_bound": 1}})");
    ASSERT_EQ(result["status"], "done") << result.dump();
    const std::vector<std::string> lines = Lines(result);
    char value[48];
    std::snprintf(value, sizeof value, "%.6g", result["result"]["objective"]["value"].get<double>());
    EXPECT_NE(std::find(lines.begin(), lines.end(), line + std::string(value)), lines.end())
        << objective << ": " << lines.at(4);
  }
}

TEST(TextReport, MonteCarloTableAlignsEveryColumnWithItsHeader) {
  const json result = RunSpec(std::string(R"({"kind": "experiment", )") + kModel +
                          R"(, "plant_ora": {"band": [0.001, 1000.0], "pairs": 1},
      "samples": 300, "noise_variance": 0.1, "model": {"free": "all"},
      "design": {"objective": "A", "fir_length": 10, "application": {"gamma": 100, "confidence": 0.95, "mode": "check"}},
      "simulation": {"method": "exact"}, "experiment": {"runs": 1, "seed": 3, "power_bounds": [1, 100]}})");
  ASSERT_EQ(result["status"], "done") << result.dump();
  const std::vector<std::string> lines = Lines(result);
  ASSERT_GE(lines.size(), 6u);
  EXPECT_EQ(lines[2], "Monte-Carlo: 1 run per power bound (seed 3), simulated plant with 2 states");
  const std::string& header = lines[3];
  EXPECT_EQ(header.substr(0, 42), "  power bound δ  b0 MAPE (%)  b1 MAPE (%)");
  for (const std::string& row : {lines[4], lines[5]}) {
    // The power column starts under its header; the applications' text under theirs.
    const std::string power = row.substr(row.rfind(' ') + 1);
    EXPECT_EQ(Column(row, power), Column(header, "max u(t)^2")) << header << "\n" << row;
    const std::string application = row.find("NOT") != std::string::npos ? "NOT satisfied" : "satisfied";
    EXPECT_EQ(Column(row, application), Column(header, "ε_SI ⊂ Θapp")) << header << "\n" << row;
    EXPECT_EQ(Column(row, " %") + 2, Column(header, "inside Θapp") + 11) << header << "\n" << row;
  }
}

TEST(TextReport, ModelReportCountsItsStates) {
  const json report = ModelReport(ParseModelSpec(json::parse(std::string("{") + kModel + "}")));
  std::ostringstream text;
  PrintModelReport(report, text);
  EXPECT_EQ(text.str().substr(0, 36), "Continuous model: 2 states, DC gain ");
}

}  // namespace
}  // namespace foid::client
