// The names of the job kinds (core/job/job_kind.h): written once, in ToString, and read back
// through EnumValues by the spec parser, the store (jobs.kind) and the request decoder.
#include "core/job/job_kind.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/job/enum_names.h"
#include "tests/support/refusal.h"

namespace foid {
namespace {

using test_support::Refusal;
using test_support::RefusalOf;

TEST(JobKind, EveryKindHasItsOwnNameAndReadsBack) {
  std::set<std::string> names;
  for (const JobKind kind : EnumValues<JobKind>::values) {
    EXPECT_EQ(JobKindFromName(ToString(kind)), kind) << ToString(kind);
    names.insert(ToString(kind));
  }
  EXPECT_EQ(names, (std::set<std::string>{"simulate", "identify", "design", "experiment",
                                          "advise", "campaign"}));
}

TEST(JobKind, ANameIsReadExactly) {
  EXPECT_EQ(JobKindFromName("Design"), std::nullopt);
  EXPECT_EQ(JobKindFromName("design "), std::nullopt);
  EXPECT_EQ(JobKindFromName(""), std::nullopt);
}

TEST(JobKind, AnUnknownNameIsRefusedWithEveryNameAndTheNearestOne) {
  EXPECT_EQ(RefusalOf([] { RequireEnumName<JobKind>("desing", "kind"); }),
            (Refusal{"kind", R"(must be "simulate", "identify", "design", "experiment", "advise" or )"
                             R"("campaign" (got "desing"); did you mean "design"?)"}));
  EXPECT_EQ(QuotedEnumNames<JobKind>(),
            R"("simulate", "identify", "design", "experiment", "advise" or "campaign")");
}

}  // namespace
}  // namespace foid
