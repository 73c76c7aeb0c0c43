// design.robust in the job contract: what is read, and every rule's rejection naming its
// field (the work bounds on scenarios included).

#include "core/job/robust_section.h"

#include <gtest/gtest.h>

#include "tests/core/job/rejected_field.h"

namespace foid {
namespace {

using nlohmann::json;

json RobustSpec(const json& robust) {
  return {{"kind", "design"},
          {"plant", {{"gain", 1.0}, {"time_constant", 1.0}, {"alpha", 0.9}}},
          {"noise_variance", 0.1},
          {"model", {{"free", "numerator"}}},
          {"design",
           {{"objective", "min-power"},
            {"application", {{"gamma", 100}, {"criterion", "relative-frequency-error"}}},
            {"robust", robust}}}};
}

TEST(RobustSection, ReadsAListAndAnIntervalWithItsEndsExact) {
  const JobSpec listed = ParseJobSpec(RobustSpec({{"alpha", {0.95, 0.85}}}));
  ASSERT_TRUE(listed.design.robust.has_value());
  EXPECT_EQ(RobustAlphas(*listed.design.robust), (std::vector<double>{0.95, 0.85}));
  const JobSpec interval =
      ParseJobSpec(RobustSpec({{"alpha_interval", {0.85, 0.95}}, {"scenarios", 3}}));
  EXPECT_EQ(RobustAlphas(*interval.design.robust), (std::vector<double>{0.85, 0.9, 0.95}));
  const std::vector<double> five = RobustAlphas(
      *ParseJobSpec(RobustSpec({{"alpha_interval", {0.5, 1.5}}, {"scenarios", 5}})).design.robust);
  EXPECT_EQ(five, (std::vector<double>{0.5, 0.75, 1.0, 1.25, 1.5}));
  EXPECT_FALSE(ParseJobSpec(json::parse(R"({"kind": "design", "noise_variance": 0.1,
      "plant": {"alpha": 0.9}, "design": {"power_bound": 1}})")).design.robust.has_value());
}

TEST(RobustSection, ScenarioPlantReplacesTheOrderOnly) {
  const JobSpec spec = ParseJobSpec(RobustSpec({{"alpha", {1.3}}}));
  const FractionalTransferFunction plant = ScenarioPlant(spec, 1.3);
  const FractionalTransferFunction expected = FractionalInertialPlant(1.0, 1.0, 1.3);
  for (double w : {0.1, 1.0, 10.0, 100.0}) {
    EXPECT_EQ(FractionalFrequencyResponse(plant, w), FractionalFrequencyResponse(expected, w))
        << w << " rad/s";
  }
}

TEST(RobustSection, RejectsBadScenariosByName) {
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha", {0.9, 2.0}}})), "design.robust.alpha[1]");
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha", {0.0}}})), "design.robust.alpha[0]");
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha", json::array()}})), "design.robust.alpha");
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha", {0.9}}, {"scenarios", 2}})),
            "design.robust.scenarios");
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha", {0.9}}, {"alpha_interval", {0.8, 1.0}}})),
            "design.robust");
  EXPECT_EQ(RejectedField(RobustSpec(json::object())), "design.robust");
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha_interval", {0.95, 0.85}}, {"scenarios", 3}})),
            "design.robust.alpha_interval");
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha_interval", {0.85, 2.5}}, {"scenarios", 3}})),
            "design.robust.alpha_interval[1]");
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha_interval", {0.85}}, {"scenarios", 3}})),
            "design.robust.alpha_interval");
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha_interval", {0.85, 0.95}}, {"scenarios", 1}})),
            "design.robust.scenarios");
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha_interval", {0.85, 0.95}}})),
            "design.robust.scenarios");
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha", {0.9}}, {"weights", {1}}})),
            "design.robust.weights");
}

TEST(RobustSection, RejectsPlantsAndApplicationSetsItCannotVary) {
  json general = RobustSpec({{"alpha", {0.9}}});
  general["plant"] = {{"num", {{1.0, 0.0}}}, {"den", {{1.0, 0.9}, {1.0, 0.0}}}};
  EXPECT_EQ(RejectedField(general), "design.robust");
  json check = RobustSpec({{"alpha", {0.9}}});
  check["design"]["objective"] = "A";
  check["design"]["power_bound"] = 1000;
  check["design"]["application"]["mode"] = "check";
  EXPECT_EQ(RejectedField(check), "design.robust");
  json none = RobustSpec({{"alpha", {0.9}}});
  none["design"]["objective"] = "A";
  none["design"]["power_bound"] = 1000;
  none["design"].erase("application");
  EXPECT_EQ(RejectedField(none), "design.robust");
  json given = RobustSpec({{"alpha", {0.9}}});
  given["design"]["application"]["criterion"] = "hessian";
  given["design"]["application"]["hessian"] = {{1.0, 0.0}, {0.0, 1.0}};
  EXPECT_EQ(RejectedField(given), "design.robust");
}

TEST(RobustSection, BoundsTheScenariosBeforeBuildingAny) {
  std::vector<double> seventeen(17, 0.9);
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha", seventeen}})), "design.robust.alpha");
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha", std::vector<double>(16, 0.9)}})), "");
  // A hostile K is refused from its number alone (expanding 10^18 orders would not finish).
  EXPECT_EQ(RejectedField(RobustSpec({{"alpha_interval", {0.85, 0.95}},
                                      {"scenarios", 1'000'000'000'000'000'000LL}})),
            "design.robust.scenarios");
}

}  // namespace
}  // namespace foid
