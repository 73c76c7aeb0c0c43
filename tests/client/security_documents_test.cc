// The governance and permissions documents `foid security` signs: what each role may publish
// and subscribe to, read back out of the XML text.

#include "client/security/security_documents.h"

#include <gtest/gtest.h>

#include <string>

#include "core/invalid_argument.h"

namespace foid::client::security {
namespace {

// The text between the first <tag> and its </tag>.
std::string Element(const std::string& xml, const std::string& tag) {
  const std::size_t open = xml.find("<" + tag + ">");
  const std::size_t close = xml.find("</" + tag + ">");
  if (open == std::string::npos || close == std::string::npos) return "(missing " + tag + ")";
  return xml.substr(open + tag.size() + 2, close - open - tag.size() - 2);
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(SecurityDocuments, EachRoleMayPublishAndSubscribeExactlyItsTopics) {
  const std::string viewer = PermissionsXml("v", "C=ZZ,O=foid,CN=v", Role::kViewer, 0, 10);
  EXPECT_EQ(Element(viewer, "publish"), "<topics><topic>foid_request</topic></topics>");
  EXPECT_EQ(Element(viewer, "subscribe"),
            "<topics><topic>foid_reply</topic><topic>foid_job_event</topic>"
            "<topic>foid_daemon</topic></topics>");
  const std::string submitter = PermissionsXml("s", "C=ZZ,O=foid,CN=s", Role::kSubmitter, 0, 10);
  EXPECT_EQ(Element(submitter, "publish"),
            "<topics><topic>foid_request</topic><topic>foid_control</topic></topics>");
  const std::string daemon = PermissionsXml("d", "C=ZZ,O=foid,CN=d", Role::kDaemon, 0, 10);
  EXPECT_EQ(Element(daemon, "subscribe"),
            "<topics><topic>foid_request</topic><topic>foid_control</topic>"
            "<topic>foid_daemon</topic><topic>foid_reply</topic></topics>");
  EXPECT_EQ(Element(daemon, "publish"),
            "<topics><topic>foid_reply</topic><topic>foid_job_event</topic>"
            "<topic>foid_daemon</topic><topic>foid_request</topic><topic>foid_control</topic>"
            "</topics>");
  for (const std::string& document : {viewer, submitter, daemon}) {
    EXPECT_EQ(Element(document, "default"), "DENY");
    EXPECT_EQ(Element(document, "max"), "230");
  }
}

TEST(SecurityDocuments, PermissionsNameTheSubjectAndTheirValidityInUtc) {
  // 0 s and 10 days after the epoch, in XML dateTime.
  const std::string xml = PermissionsXml("alice", "C=ZZ,O=foid,CN=alice", Role::kViewer, 0, 10);
  EXPECT_EQ(Element(xml, "subject_name"), "C=ZZ,O=foid,CN=alice");
  EXPECT_EQ(Element(xml, "not_before"), "1970-01-01T00:00:00");
  EXPECT_EQ(Element(xml, "not_after"), "1970-01-11T00:00:00");
  EXPECT_TRUE(Has(xml, "<grant name=\"alice\">"));
}

TEST(SecurityDocuments, GovernanceLetsNoUnauthenticatedParticipantInAndEncryptsTopics) {
  const std::string xml = GovernanceXml();
  EXPECT_EQ(Element(xml, "allow_unauthenticated_participants"), "false");
  EXPECT_EQ(Element(xml, "enable_join_access_control"), "true");
  EXPECT_EQ(Element(xml, "data_protection_kind"), "ENCRYPT");
  EXPECT_EQ(Element(xml, "metadata_protection_kind"), "ENCRYPT");
  EXPECT_EQ(Element(xml, "discovery_protection_kind"), "ENCRYPT");
  EXPECT_EQ(Element(xml, "enable_read_access_control"), "true");
  EXPECT_EQ(Element(xml, "enable_write_access_control"), "true");
  EXPECT_EQ(Element(xml, "topic_expression"), "*");
}

TEST(SecurityDocuments, OnlySubmitterAndViewerAreClientRoles) {
  EXPECT_EQ(ParseClientRole("submitter"), Role::kSubmitter);
  EXPECT_EQ(ParseClientRole("viewer"), Role::kViewer);
  for (const char* text : {"daemon", "admin", "", "Viewer"}) {
    try {
      ParseClientRole(text);
      ADD_FAILURE() << text << " accepted";
    } catch (const InvalidArgument& error) {
      EXPECT_EQ(error.field(), "--role");
    }
  }
}

}  // namespace
}  // namespace foid::client::security
