#include "client/query_filter.h"

#include <gtest/gtest.h>

#include "core/invalid_argument.h"

namespace foid::client {
namespace {

using nlohmann::json;

TEST(QueryFilter, TurnsConditionsIntoTheQueryBody) {
  EXPECT_EQ(QueryBodyFromConditions({"alpha=0.9"}), (json{{"alpha", 0.9}}));
  EXPECT_EQ(QueryBodyFromConditions({"alpha>=0.8, alpha<=1.0", "objective=A"}),
            (json{{"alpha_min", 0.8}, {"alpha_max", 1.0}, {"objective", "A"}}));
  EXPECT_EQ(QueryBodyFromConditions({"power_bound>10", "delta<=1000"}),
            (json{{"power_bound_min", 10.0}, {"power_bound_max", 1000.0}}));
  EXPECT_EQ(QueryBodyFromConditions({"power_bound=170"}),
            (json{{"power_bound_min", 170.0}, {"power_bound_max", 170.0}}));
  EXPECT_EQ(QueryBodyFromConditions({"created>=2026-12-01,created<2026-12-14T12:00,kind=design,status=done"}),
            (json{{"created_after", "2026-12-01"}, {"created_before", "2026-12-14T12:00"},
                  {"kind", "design"}, {"status", "done"}}));
  EXPECT_EQ(QueryBodyFromConditions({}), json::object());
}

TEST(QueryFilter, RejectsMalformedConditionsNamingWhere) {
  for (const char* condition : {"alpha", "=0.9", "alpha=", "alpha=high", "colour=red",
                                "kind>=design", "created=2026-12-01"}) {
    try {
      QueryBodyFromConditions({condition});
      ADD_FAILURE() << "accepted " << condition;
    } catch (const InvalidArgument& error) {
      EXPECT_EQ(error.field(), "--where") << condition;
    }
  }
}

}  // namespace
}  // namespace foid::client
