#include "proto/dds_error.h"

#include <string>

#include <dds/dds.h>
#include <gtest/gtest.h>

namespace foid::transport {
namespace {

TEST(DdsErrorTest, MessageNamesTheCallAndTheReturnCode) {
  try {
    CheckDds(DDS_RETCODE_BAD_PARAMETER, "dds_create_reader(foid_reply)");
    FAIL() << "CheckDds accepted an error code";
  } catch (const DdsError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("dds_create_reader(foid_reply)"), std::string::npos) << message;
    EXPECT_NE(message.find(dds_strretcode(DDS_RETCODE_BAD_PARAMETER)), std::string::npos)
        << message;
    EXPECT_EQ(error.return_code(), DDS_RETCODE_BAD_PARAMETER);
  }
}

TEST(DdsErrorTest, NonNegativeResultsPassThrough) {
  EXPECT_EQ(CheckDds(DDS_RETCODE_OK, "dds_write"), DDS_RETCODE_OK);
  EXPECT_EQ(CheckDds(12345, "dds_create_topic"), 12345);
}

TEST(DdsErrorTest, IsARuntimeError) {
  EXPECT_THROW(CheckDds(DDS_RETCODE_TIMEOUT, "dds_write"), std::runtime_error);
}

}  // namespace
}  // namespace foid::transport
