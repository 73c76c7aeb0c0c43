#include "proto/uuid.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

namespace foid::transport {
namespace {

TEST(UuidTest, IsVersionFourInCanonicalText) {
  for (int i = 0; i < 100; ++i) {
    const std::string uuid = RandomUuid();
    ASSERT_EQ(uuid.size(), 36u) << uuid;
    for (std::size_t j = 0; j < uuid.size(); ++j) {
      if (j == 8 || j == 13 || j == 18 || j == 23) {
        EXPECT_EQ(uuid[j], '-') << uuid;
      } else {
        EXPECT_NE(std::string("0123456789abcdef").find(uuid[j]), std::string::npos) << uuid;
      }
    }
    EXPECT_EQ(uuid[14], '4') << uuid;                                  // version
    EXPECT_NE(std::string("89ab").find(uuid[19]), std::string::npos) << uuid;  // variant
  }
}

TEST(UuidTest, DoesNotRepeat) {
  std::set<std::string> seen;
  for (int i = 0; i < 10000; ++i) EXPECT_TRUE(seen.insert(RandomUuid()).second);
}

}  // namespace
}  // namespace foid::transport
