#include "client/security/security_documents.h"

#include <vector>

#include "core/invalid_argument.h"
#include "proto/wire_messages.h"

namespace foid::client::security {
namespace {

std::string DomainRange() {
  return "<domains><id_range><min>0</min><max>" + std::to_string(kMaxDomainId) +
         "</max></id_range></domains>";
}

std::string Topics(const std::vector<const char*>& topics) {
  std::string text = "<topics>";
  for (const char* topic : topics) text += std::string("<topic>") + topic + "</topic>";
  return text + "</topics>";
}

// XML's dateTime in UTC, as the permissions' <validity> wants it.
std::string DateTime(std::time_t time) {
  std::tm utc{};
  gmtime_r(&time, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
}

struct Grants {
  std::vector<const char*> publish;
  std::vector<const char*> subscribe;
};

Grants GrantsOf(Role role) {
  using namespace transport;
  switch (role) {
    // A daemon also asks its peers (find_requests on kRequestTopic, their replies) at start,
    // and announces itself and reads the others' announcements (kDaemonTopic); a coordinator of
    // a spread experiment submits and cancels its parts on peers (kControlTopic).
    case Role::kDaemon:
      return {{kReplyTopic, kJobEventTopic, kDaemonTopic, kRequestTopic, kControlTopic},
              {kRequestTopic, kControlTopic, kDaemonTopic, kReplyTopic}};
    case Role::kSubmitter:
      return {{kRequestTopic, kControlTopic}, {kReplyTopic, kJobEventTopic, kDaemonTopic}};
    case Role::kViewer: return {{kRequestTopic}, {kReplyTopic, kJobEventTopic, kDaemonTopic}};
  }
  return {};
}

}  // namespace

const char* ToString(Role role) {
  switch (role) {
    case Role::kDaemon: return "daemon";
    case Role::kSubmitter: return "submitter";
    case Role::kViewer: return "viewer";
  }
  return "unknown";
}

Role ParseClientRole(const std::string& text) {
  if (text == "submitter") return Role::kSubmitter;
  if (text == "viewer") return Role::kViewer;
  throw InvalidArgument("--role", "must be submitter or viewer (got \"" + text + "\")");
}

std::string GovernanceXml() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      )" + DomainRange() + R"(
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string PermissionsXml(const std::string& name, const std::string& subject, Role role,
                           std::time_t not_before, int valid_days) {
  const Grants grants = GrantsOf(role);
  const std::time_t not_after = not_before + static_cast<std::time_t>(valid_days) * 86400;
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")" + name + R"(">
      <subject_name>)" + subject + R"(</subject_name>
      <validity>
        <not_before>)" + DateTime(not_before) + R"(</not_before>
        <not_after>)" + DateTime(not_after) + R"(</not_after>
      </validity>
      <allow_rule>
        )" + DomainRange() + R"(
        <publish>)" + Topics(grants.publish) + R"(</publish>
        <subscribe>)" + Topics(grants.subscribe) + R"(</subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

}  // namespace foid::client::security
