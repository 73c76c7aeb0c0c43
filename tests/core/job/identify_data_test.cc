// An identify job's data on their way into the fit: the warnings on offsets and sampling, and
// identification.preprocess, through the real runner.
#include "core/job/identify_data.h"

#include <gtest/gtest.h>

#include "core/job/job_runner.h"

namespace foid {
namespace {

using nlohmann::json;

// u alternates ±1 (mean 0) unless given.
JobSpec IdentifySpec(std::vector<double> y, double sampling_time_s, std::vector<double> u = {}) {
  for (std::size_t k = 0; u.size() < y.size(); ++k) u.push_back(k % 2 == 0 ? 1.0 : -1.0);
  return ParseJobSpec({{"kind", "identify"},
                       {"plant", {{"gain", 2.0}, {"alpha", 0.9}}},
                       {"sampling_time", sampling_time_s},
                       {"data", {{"u", u}, {"y", y}}}});
}

TEST(IdentifyDataWarnings, WarnsOfAnOutputOffsetUnlessPreprocessingWasAskedFor) {
  JobSpec spec = IdentifySpec({5, 6, 5, 6}, 0.05);
  EXPECT_EQ(IdentifyDataWarnings(spec),
            std::vector<std::string>{
                "data.y: an offset of 5.5 (the output's mean 5.5 less the plant's DC gain 2 "
                "times the input's mean 0) exceeds a quarter of the output's standard deviation "
                "0.5, and identification.preprocess is \"none\": the offset is fitted as the "
                "plant's response; give \"remove-means\" or \"remove-trends\" if the data were "
                "taken about an operating point"});
  spec.data_preprocessing = DataPreprocessing::kRemoveMeans;
  EXPECT_TRUE(IdentifyDataWarnings(spec).empty());
  EXPECT_TRUE(IdentifyDataWarnings(IdentifySpec({-1, 1, -1.5, 1}, 0.05)).empty());
  // A step test: the input's mean 1 through the DC gain 2 explains the output's mean.
  EXPECT_TRUE(IdentifyDataWarnings(IdentifySpec({1.9, 2.1, 2.0, 2.0}, 0.05, {1, 1, 1, 1})).empty());
  // Without a plant the whole mean counts.
  JobSpec structure = ParseJobSpec(json::parse(R"({"kind": "identify", "model": {"structure": {"nb": 1, "nf": 0}},
      "data": {"u": [1, -1, 1, -1, 1, -1], "y": [5, 6, 5, 6, 5, 6]}})"));
  EXPECT_EQ(IdentifyDataWarnings(structure)[0].rfind("data.y: an offset of 5.5 (the output's mean) exceeds", 0), 0u)
      << IdentifyDataWarnings(structure)[0];
}

TEST(IdentifyDataWarnings, WarnsWhenNyquistLiesBelowTheOraBand) {
  EXPECT_EQ(IdentifyDataWarnings(IdentifySpec({-1, 1, -1, 1}, 50.0)),
            std::vector<std::string>{
                "sampling_time: the Nyquist frequency pi/Ts = 0.06283 rad/s lies below "
                "model_ora's band [0.1, 100] rad/s: the data cannot show the dynamics the ORA "
                "approximates (a sampling_time below 31.42 s would)"});
  EXPECT_TRUE(IdentifyDataWarnings(IdentifySpec({-1, 1, -1, 1}, 31.0)).empty());
}

// Data of the α = 0.9 plant (examples/simulate_alpha_0.9.json, exact recursion) with an offset
// of 5 on the output: removing means makes the fit blind to the offset, to rounding.
TEST(PreprocessIdentifyData, RemovingMeansMakesTheFitBlindToAnOffset) {
  const json simulated = RunJobJson(ParseJobSpec(json::parse(R"({
      "kind": "simulate", "plant": {"alpha": 0.9}, "sampling_time": 0.05, "samples": 500,
      "noise_variance": 0.01, "simulation": {"method": "exact"}})")));
  const std::vector<double> u = simulated["result"]["simulation"]["u"];
  std::vector<double> y = simulated["result"]["simulation"]["y"];
  const auto identify = [&](const std::vector<double>& output, const std::string& preprocess) {
    return RunJobJson(ParseJobSpec({{"kind", "identify"},
                                {"plant", {{"alpha", 0.9}}},
                                {"model", {{"free", "numerator"}}},
                                {"identification", {{"preprocess", preprocess}}},
                                {"data", {{"u", u}, {"y", output}}}}))["result"];
  };
  const json plain = identify(y, "remove-means");
  for (double& value : y) value += 5.0;
  const json offset = identify(y, "remove-means");
  const json ignored = identify(y, "none");
  EXPECT_EQ(offset["preprocess"]["method"], "remove-means");
  EXPECT_NEAR(offset["preprocess"]["y"]["offset"].get<double>(),
              plain["preprocess"]["y"]["offset"].get<double>() + 5.0, 1e-12);
  EXPECT_EQ(offset["preprocess"]["y"]["slope_per_s"], 0.0);
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_NEAR(offset["estimate"]["theta"][i].get<double>(), plain["estimate"]["theta"][i].get<double>(), 1e-9) << i;
  EXPECT_TRUE(offset["warnings"].empty());
  EXPECT_EQ(ignored["preprocess"], json({{"method", "none"}}));
  ASSERT_EQ(ignored["warnings"].size(), 1u);
  EXPECT_EQ(ignored["warnings"][0].get<std::string>().rfind("data.y: an offset of 4.", 0), 0u)
      << ignored["warnings"];
  EXPECT_LT(ignored["estimate"]["fit"].get<double>(), offset["estimate"]["fit"].get<double>() - 10.0);
}

}  // namespace
}  // namespace foid
