#include "client/query_filter.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"

namespace foid::client {
namespace {

using nlohmann::json;

TEST(QueryFilter, TurnsConditionsIntoTheQueryBody) {
  EXPECT_EQ(QueryBodyFromConditions({"alpha=0.9"}), (json{{"alpha", 0.9}}));
  EXPECT_EQ(QueryBodyFromConditions({"alpha>=0.8, alpha<=1.0", "objective=A"}),
            (json{{"alpha_min", 0.8}, {"alpha_max", 1.0}, {"objective", "A"}}));
  EXPECT_EQ(QueryBodyFromConditions({"power_bound>=10", "delta<=1000"}),
            (json{{"power_bound_min", 10.0}, {"power_bound_max", 1000.0}}));
  EXPECT_EQ(QueryBodyFromConditions({"power_bound=170"}),
            (json{{"power_bound_min", 170.0}, {"power_bound_max", 170.0}}));
  EXPECT_EQ(QueryBodyFromConditions({"created>=2026-12-01,created<=2026-12-14T12:00,kind=design,status=done"}),
            (json{{"created_after", "2026-12-01"}, {"created_before", "2026-12-14T12:00"},
                  {"kind", "design"}, {"status", "done"}}));
  EXPECT_EQ(QueryBodyFromConditions({}), json::object());
}

// The body's bounds are inclusive; a strict condition becomes the neighbouring double, so that
// the stored value itself is left out and nothing else is.
TEST(QueryFilter, StrictBoundsLeaveTheValueOut) {
  const json above = QueryBodyFromConditions({"alpha>0.9"});
  const double alpha_min = above.at("alpha_min");
  EXPECT_GT(alpha_min, 0.9);
  EXPECT_EQ(std::nextafter(alpha_min, 0.0), 0.9);  // the very next double: no α in between
  const json below = QueryBodyFromConditions({"power_bound<1000"});
  const double power_bound_max = below.at("power_bound_max");
  EXPECT_LT(power_bound_max, 1000.0);
  EXPECT_EQ(std::nextafter(power_bound_max, 2000.0), 1000.0);
  const json range = QueryBodyFromConditions({"delta>10,alpha<1.0"});
  EXPECT_EQ(range.at("power_bound_min").get<double>(), std::nextafter(10.0, 11.0));
  EXPECT_EQ(range.at("alpha_max").get<double>(), std::nextafter(1.0, 0.0));
  // nlohmann::json writes the next double with enough digits to read back the same.
  EXPECT_EQ(json::parse(above.dump()).at("alpha_min").get<double>(), alpha_min);
}

TEST(QueryFilter, RejectsMalformedConditionsNamingWhere) {
  for (const char* condition : {"alpha", "=0.9", "alpha=", "alpha=high", "colour=red",
                                "kind>=design", "created=2026-12-01", "created>2026-12-01",
                                "created<2026-12-01", "alpha>=nan", "alpha=inf",
                                "power_bound<=-infinity", "delta>NAN", "alpha=>0.9"}) {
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
