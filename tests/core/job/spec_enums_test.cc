#include "core/job/spec_enums.h"

#include <gtest/gtest.h>

#include "core/job/job_spec.h"
#include "tests/core/job/rejected_field.h"

namespace foid {
namespace {

using nlohmann::json;

json DesignSpec() {
  return json::parse(R"({
    "kind": "design", "plant": {"alpha": 1.0}, "noise_variance": 0.1,
    "design": {"objective": "A", "fir_length": 10, "power_bound": 1,
               "application": {"gamma": 100, "confidence": 0.95}}
  })");
}

json With(json spec, const json::json_pointer& pointer, const json& value) {
  spec[pointer] = value;
  return spec;
}

// Each documented name (docs/job-spec.md "Fields") reads as its enum value, and the value's
// ToString is that name again.
TEST(SpecEnums, EveryDocumentedNameReadsAsItsValue) {
  for (const auto& [name, criterion] :
       {std::pair{"relative-frequency-error", DesignCriterion::kRelativeFrequencyError},
        std::pair{"frequency-error", DesignCriterion::kFrequencyError}}) {
    const JobSpec spec =
        ParseJobSpec(With(DesignSpec(), "/design/application/criterion"_json_pointer, name));
    EXPECT_EQ(spec.design.criterion, criterion) << name;
    EXPECT_STREQ(ToString(criterion), name);
  }
  EXPECT_STREQ(ToString(DesignCriterion::kHessian), "hessian");
  for (const auto& [name, backend] :
       {std::pair{"csdp", SdpBackend::kCsdp}, std::pair{"dsdp", SdpBackend::kDsdp}}) {
    EXPECT_EQ(ParseJobSpec(With(DesignSpec(), "/design/solver"_json_pointer, name)).design.solver,
              backend)
        << name;
    EXPECT_STREQ(ToString(backend), name);
  }
  for (const auto& [name, free_set] :
       {std::pair{"all", FreeSet::kAll}, std::pair{"numerator", FreeSet::kNumerator},
        std::pair{"denominator", FreeSet::kDenominator}}) {
    EXPECT_EQ(ParseJobSpec(With(DesignSpec(), "/model"_json_pointer, {{"free", name}})).free_set,
              free_set)
        << name;
    EXPECT_STREQ(ToString(free_set), name);
  }
  const JobSpec listed = ParseJobSpec(With(DesignSpec(), "/model"_json_pointer, {{"free", {0, 1}}}));
  EXPECT_EQ(listed.free_set, FreeSet::kIndices);
  EXPECT_EQ(listed.free, (std::vector<int>{0, 1}));
  const JobSpec defaults = ParseJobSpec(DesignSpec());
  EXPECT_EQ(defaults.design.criterion, DesignCriterion::kRelativeFrequencyError);
  EXPECT_EQ(defaults.design.solver, SdpBackend::kCsdp);
  EXPECT_EQ(defaults.free_set, FreeSet::kAll);
}

// An unknown name is refused by its field, with every name the field takes and the nearest
// one when the name looks like a slip of the keyboard.
TEST(SpecEnums, AnUnknownNameIsRefusedByFieldWithTheNames) {
  EXPECT_EQ(Refusal(With(DesignSpec(), "/design/solver"_json_pointer, "csdpp")),
            "design.solver: must be \"csdp\" or \"dsdp\" (got \"csdpp\"); did you mean \"csdp\"?");
  EXPECT_EQ(Refusal(With(DesignSpec(), "/design/solver"_json_pointer, "mosek")),
            "design.solver: must be \"csdp\" or \"dsdp\" (got \"mosek\")");
  EXPECT_EQ(Refusal(With(DesignSpec(), "/design/application/criterion"_json_pointer,
                         "frequncy-error")),
            "design.application.criterion: must be \"relative-frequency-error\", "
            "\"frequency-error\" or \"hessian\" (got \"frequncy-error\"); did you mean "
            "\"frequency-error\"?");
  EXPECT_EQ(Refusal(With(DesignSpec(), "/model"_json_pointer, {{"free", "numerater"}})),
            "model.free: must be \"all\", \"numerator\", \"denominator\" or a list of θ indices "
            "(got \"numerater\"); did you mean \"numerator\"?");
  // "indices" is how the listed set is known inside, never a name the spec may give.
  EXPECT_EQ(RejectedField(With(DesignSpec(), "/model"_json_pointer, {{"free", "indices"}})),
            "model.free");
}

}  // namespace
}  // namespace foid
