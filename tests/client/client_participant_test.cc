// The client's Cyclone configuration: the user's CYCLONEDDS_URI, then the client's own
// fragment; and the variable as the user set it once the participant exists.

#include "client/client_participant.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "client/command_error.h"
#include "client/exit_codes.h"
#include "proto/participant.h"
#include "tests/proto/loopback_domain.h"
#include "tests/support/temp_directory.h"

namespace foid::client {
namespace {

TEST(ClientDdsConfig, IsTheFragmentAloneWithoutAUserConfiguration) {
  EXPECT_EQ(ClientDdsConfig(nullptr), kClientConfigFragment);
  EXPECT_EQ(ClientDdsConfig(""), kClientConfigFragment);
}

TEST(ClientDdsConfig, AppendsTheFragmentAfterTheUsersSources) {
  EXPECT_EQ(ClientDdsConfig("file:///etc/cyclone.xml"),
            std::string("file:///etc/cyclone.xml,") + kClientConfigFragment);
}

// Cyclone takes the setting from the combined configuration: its config trace (asked for by
// the user's part, as a user could) shows WriterLingerDuration at 0 s where its default is
// 1 s; and the variable is the user's again once the participant exists.
TEST(CreateClientParticipant, CycloneAppliesTheFragmentAndTheVariableIsRestored) {
  const std::uint32_t domain = transport::test_support::UseLoopbackDomain();
  const test_support::TempDirectory directory("foid-client-participant");
  const std::string trace = directory.File("cyclone.log");
  const std::string user_uri =
      std::string(std::getenv("CYCLONEDDS_URI")) +
      ",<CycloneDDS><Domain id=\"any\"><Tracing><Category>config</Category><OutputFile>" + trace +
      "</OutputFile></Tracing></Domain></CycloneDDS>";
  setenv("CYCLONEDDS_URI", user_uri.c_str(), 1);
  {
    const transport::Participant participant = CreateClientParticipant(domain, "");
    EXPECT_GT(participant.handle(), 0);
    ASSERT_NE(std::getenv("CYCLONEDDS_URI"), nullptr);
    EXPECT_EQ(std::string(std::getenv("CYCLONEDDS_URI")), user_uri);
  }
  std::ifstream file(trace);
  const std::string log((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_NE(log.find("Domain/Internal/WriterLingerDuration/#text: 0 s"), std::string::npos) << log;
}

// A folder that holds no identity is the user's mistake, said as the CLI says it: the option
// and exit code 2; the variable is the user's again all the same.
TEST(CreateClientParticipant, AFolderWithoutAnIdentityIsInvalidInputOnSecurity) {
  const std::uint32_t domain = transport::test_support::UseLoopbackDomain();
  const test_support::TempDirectory directory("foid-client-participant");
  const std::string user_uri = std::getenv("CYCLONEDDS_URI");
  try {
    CreateClientParticipant(domain, directory.path().string());
    FAIL() << "a participant was made with an empty identity folder";
  } catch (const CommandError& error) {
    EXPECT_EQ(error.field(), "--security");
    // The folder's missing file, or (where Cyclone's security plugins are not installed) where
    // they were looked for: either way what the transport said, unchanged.
    EXPECT_FALSE(error.rule().empty());
    EXPECT_EQ(error.exit_code(), kExitInvalidInput);
  }
  EXPECT_EQ(std::string(std::getenv("CYCLONEDDS_URI")), user_uri);
}

}  // namespace
}  // namespace foid::client
