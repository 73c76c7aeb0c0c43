#pragma once

#include <ctime>
#include <string>

namespace foid::client::security {

/// What an identity may do on foid's topics (docs/service.md "DDS Security").
enum class Role {
  kDaemon,     ///< reads requests (foid_request, foid_control), writes replies and job events
  kSubmitter,  ///< every method: writes foid_request and foid_control
  kViewer,     ///< health, status, wait, result, list, query: writes foid_request only
};

/// "daemon", "submitter", "viewer".
const char* ToString(Role role);
/// "submitter" or "viewer" (the roles add-client issues); throws InvalidArgument naming --role.
Role ParseClientRole(const std::string& text);

/// The DDS domains every document covers: 0..230, the most Cyclone's access-control parser
/// accepts in a document (foid's --domain itself goes to 232).
inline constexpr int kMaxDomainId = 230;

/// The governance document (before signing): no unauthenticated participant joins, discovery,
/// liveliness and every topic's data and metadata are encrypted, reading and writing each
/// topic needs a grant.
std::string GovernanceXml();

/// The permissions document of one identity (before signing): `subject` is its certificate's
/// subject as "C=..,O=..,CN=.."; the grant is valid from `not_before` for `valid_days` and
/// allows what `role` needs, denying everything else.
std::string PermissionsXml(const std::string& name, const std::string& subject, Role role,
                           std::time_t not_before, int valid_days);

}  // namespace foid::client::security
