#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "client/security/security_documents.h"

namespace foid::client::security {

/// One identity folder issued by the project CA.
struct Identity {
  std::string name;
  Role role = Role::kViewer;
  std::filesystem::path folder;  ///< what `--security` takes
  std::string subject;           ///< its certificate's subject, "C=..,O=..,CN=NAME"
};

/// The project's CA in `project/ca` and the identity folders `project/NAME`, all written with
/// the openssl command (docs/service.md "DDS Security"). The CA key stays in project/ca; every identity
/// folder holds only what its owner needs.
///
/// Init writes the CA (EC prime256v1, 10 years), the signed governance, an empty revocation
/// list and the identities daemon, submitter and viewer. Throws InvalidArgument naming DIR if
/// the folder already holds a CA, OpensslError if openssl fails.
std::vector<Identity> InitProject(const std::filesystem::path& project);

/// Issues `name` (letters, digits, '.', '_', '-'; at most 64; not "ca") with `role`. Throws
/// InvalidArgument naming NAME if it is taken (also by a revoked identity) or malformed.
Identity AddClient(const std::filesystem::path& project, const std::string& name, Role role);

/// Revokes `name`'s certificate and writes the new revocation list into project/ca and every
/// identity folder that is not revoked (returned). A running foidd reads the list when it
/// starts: restart it to shut the revoked identity out. Throws InvalidArgument naming NAME if
/// no such identity was issued or it is already revoked.
std::vector<std::filesystem::path> Revoke(const std::filesystem::path& project,
                                          const std::string& name);

}  // namespace foid::client::security
