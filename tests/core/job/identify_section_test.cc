// model.structure and identification.estimate in the job contract: what is read, and every
// rule's rejection naming its field.

#include "core/job/identify_section.h"

#include <gtest/gtest.h>

#include "tests/core/job/rejected_field.h"

namespace foid {
namespace {

using nlohmann::json;

json Data(int samples) {
  json u = json::array();
  json y = json::array();
  for (int t = 0; t < samples; ++t) {
    u.push_back(t % 3 == 0 ? 1.0 : -1.0);
    y.push_back(0.01 * t);
  }
  return {{"u", u}, {"y", y}};
}

json StructureSpec() {
  return {{"kind", "identify"},
          {"sampling_time", 0.05},
          {"model", {{"structure", {{"nb", 2}, {"nf", 1}, {"nk", 0}}}}},
          {"data", Data(20)}};
}

json EstimateSpec() {
  return {{"kind", "identify"},
          {"plant", {{"gain", 0.5}, {"time_constant", 2.0}, {"alpha", 0.6}}},
          {"identification", {{"estimate", {"alpha", "gain"}}}},
          {"data", Data(20)}};
}

json With(json spec, const json::json_pointer& pointer, const json& value) {
  spec[pointer] = value;
  return spec;
}

json Without(json spec, const json::json_pointer& pointer) {
  spec[pointer.parent_pointer()].erase(pointer.back());
  return spec;
}

TEST(IdentifySection, ReadsAStructureWithoutAPlant) {
  const JobSpec spec = ParseJobSpec(StructureSpec());
  ASSERT_TRUE(spec.structure.has_value());
  EXPECT_EQ(spec.structure->nb, 2);
  EXPECT_EQ(spec.structure->nf, 1);
  EXPECT_EQ(spec.structure->nk, 0);
  EXPECT_EQ(ParseJobSpec(Without(StructureSpec(), "/model/structure/nk"_json_pointer)).structure->nk, 1);
  EXPECT_FALSE(ParseJobSpec(EstimateSpec()).structure.has_value());
}

TEST(IdentifySection, RejectsBadStructuresByName) {
  const json s = StructureSpec();
  EXPECT_EQ(RejectedField(With(s, "/model/structure/nb"_json_pointer, 0)), "model.structure.nb");
  EXPECT_EQ(RejectedField(With(s, "/model/structure/nb"_json_pointer, 1.5)), "model.structure.nb");
  EXPECT_EQ(RejectedField(With(s, "/model/structure/nf"_json_pointer, -1)), "model.structure.nf");
  EXPECT_EQ(RejectedField(With(s, "/model/structure/nk"_json_pointer, -2)), "model.structure.nk");
  EXPECT_EQ(RejectedField(With(s, "/model/structure/nk"_json_pointer, 1e12)), "model.structure.nk");
  EXPECT_EQ(RejectedField(Without(s, "/model/structure/nf"_json_pointer)), "model.structure.nf");
  EXPECT_EQ(RejectedField(With(s, "/model/structure/na"_json_pointer, 1)), "model.structure.na");
  // 20 samples less max(nf, nk + nb − 1) = 1 leave 19 rows; nb + nf = 10 needs 20.
  EXPECT_EQ(RejectedField(With(s, "/model/structure/nb"_json_pointer, 9)), "model.structure");
  EXPECT_EQ(RejectedField(With(s, "/model/free"_json_pointer, "numerator")), "model.free");
  EXPECT_EQ(RejectedField(With(s, "/model/free"_json_pointer, "all")), "");
  EXPECT_EQ(RejectedField(With(s, "/plant"_json_pointer, {{"alpha", 0.9}})), "plant");
  EXPECT_EQ(RejectedField(With(s, "/model_ora"_json_pointer, {{"pairs", 3}})), "model_ora");
  EXPECT_EQ(RejectedField(With(s, "/kind"_json_pointer, "simulate")), "model.structure");
}

TEST(IdentifySection, ReadsTheParametersToEstimate) {
  const JobSpec spec = ParseJobSpec(EstimateSpec());
  ASSERT_EQ(spec.fractional_estimate.size(), 2u);
  EXPECT_EQ(spec.fractional_estimate[0], FractionalParameter::kAlpha);
  EXPECT_EQ(spec.fractional_estimate[1], FractionalParameter::kGain);
}

TEST(IdentifySection, RejectsBadEstimatesByName) {
  const json s = EstimateSpec();
  const json::json_pointer estimate = "/identification/estimate"_json_pointer;
  EXPECT_EQ(RejectedField(With(s, estimate, json::array())), "identification.estimate");
  EXPECT_EQ(RejectedField(With(s, estimate, "alpha")), "identification.estimate");
  EXPECT_EQ(RejectedField(With(s, estimate, {"alpha", "beta"})), "identification.estimate[1]");
  EXPECT_EQ(RejectedField(With(s, estimate, {"alpha", 3})), "identification.estimate[1]");
  EXPECT_EQ(RejectedField(With(s, estimate, {"gain", "gain"})), "identification.estimate[1]");
  EXPECT_EQ(RejectedField(With(s, "/plant/alpha"_json_pointer, 2.5)), "plant.alpha");
  EXPECT_EQ(RejectedField(With(s, "/plant"_json_pointer, {{"num", {{1, 0}}}, {"den", {{1, 0.5}, {1, 0}}}})),
            "identification.estimate");
  json experiment = {{"kind", "experiment"},
                     {"plant", {{"alpha", 0.9}}},
                     {"noise_variance", 0.1},
                     {"design", {{"objective", "A"}, {"power_bound", 1.0}}},
                     {"identification", {{"estimate", {"alpha"}}}}};
  EXPECT_EQ(RejectedField(experiment), "identification.estimate");
  experiment.erase("identification");
  EXPECT_EQ(RejectedField(experiment), "");
  json structure = StructureSpec();
  structure["identification"] = {{"estimate", {"alpha"}}};
  EXPECT_EQ(RejectedField(structure), "identification.estimate");
}

}  // namespace
}  // namespace foid
