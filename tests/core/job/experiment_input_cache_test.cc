#include "core/job/experiment_input_cache.h"

#include <gtest/gtest.h>

#include "core/invalid_argument.h"

namespace foid {
namespace {

// A stand-in design that records how often it ran; the cache never looks inside an input.
ExperimentInput Labelled(int label, int& designs) {
  ++designs;
  ExperimentInput input;
  input.plant_states = label;
  return input;
}

TEST(ExperimentInputCache, DesignsEachSpecAndBoundOnce) {
  ExperimentInputCache cache(4);
  int designs = 0;
  EXPECT_EQ(cache.FindOrDesign("a", 0, [&] { return Labelled(1, designs); }).plant_states, 1);
  EXPECT_EQ(cache.FindOrDesign("a", 0, [&] { return Labelled(9, designs); }).plant_states, 1);
  EXPECT_EQ(cache.FindOrDesign("a", 1, [&] { return Labelled(2, designs); }).plant_states, 2);
  EXPECT_EQ(cache.FindOrDesign("b", 0, [&] { return Labelled(3, designs); }).plant_states, 3);
  EXPECT_EQ(cache.FindOrDesign("a", 1, [&] { return Labelled(9, designs); }).plant_states, 2);
  EXPECT_EQ(designs, 3);
  EXPECT_EQ(cache.misses(), 3u);
  EXPECT_EQ(cache.hits(), 2u);
}

TEST(ExperimentInputCache, EvictsTheLeastRecentlyUsed) {
  ExperimentInputCache cache(2);
  int designs = 0;
  cache.FindOrDesign("a", 0, [&] { return Labelled(1, designs); });
  cache.FindOrDesign("b", 0, [&] { return Labelled(2, designs); });
  cache.FindOrDesign("a", 0, [&] { return Labelled(9, designs); });  // a is now the most recent
  cache.FindOrDesign("c", 0, [&] { return Labelled(3, designs); });  // evicts b
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.FindOrDesign("a", 0, [&] { return Labelled(9, designs); }).plant_states, 1);
  EXPECT_EQ(cache.FindOrDesign("b", 0, [&] { return Labelled(4, designs); }).plant_states, 4);
  EXPECT_EQ(designs, 4);
}

TEST(ExperimentInputCache, AFailedDesignLeavesTheCacheAsItWas) {
  ExperimentInputCache cache(1);
  int designs = 0;
  cache.FindOrDesign("a", 0, [&] { return Labelled(1, designs); });
  EXPECT_THROW(cache.FindOrDesign("b", 0, []() -> ExperimentInput {
    throw InvalidArgument("design", "refused");
  }), InvalidArgument);
  EXPECT_EQ(cache.FindOrDesign("a", 0, [&] { return Labelled(9, designs); }).plant_states, 1);
  EXPECT_THROW(ExperimentInputCache(0), InvalidArgument);
}

}  // namespace
}  // namespace foid
