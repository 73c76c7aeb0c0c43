#include "client/security/security_cli.h"

#include <iostream>
#include <nlohmann/json.hpp>

#include "client/security/project_ca.h"

namespace foid::client::security {
namespace {

using nlohmann::json;

json IdentityJson(const Identity& identity) {
  return {{"name", identity.name},
          {"role", ToString(identity.role)},
          {"folder", identity.folder.string()},
          {"subject", identity.subject}};
}

void PrintIdentity(const Identity& identity) {
  std::cout << "  " << identity.name << " (" << ToString(identity.role) << "): --security "
            << identity.folder.string() << "\n";
}

}  // namespace

SecurityCommands::SecurityCommands(CLI::App& app) {
  CLI::App* security = app.add_subcommand(
      "security", "DDS Security: a project CA, signed governance and per-client identities");
  security->require_subcommand(1);
  init_ = security->add_subcommand(
      "init", "Write a CA, the governance and the identities daemon, submitter and viewer");
  add_client_ = security->add_subcommand("add-client", "Issue another client identity");
  revoke_ = security->add_subcommand(
      "revoke", "Withdraw an identity (foidd refuses it after its next start)");
  for (CLI::App* sub : {init_, add_client_, revoke_}) {
    sub->add_option("DIR", project_, "project folder (its CA is in DIR/ca)")->required();
  }
  for (CLI::App* sub : {add_client_, revoke_})
    sub->add_option("NAME", name_, "identity name (its folder is DIR/NAME)")->required();
  add_client_->add_option("--role", role_, "submitter (every method) or viewer (read-only)")
      ->required();
}

bool SecurityCommands::Selected() const { return *init_ || *add_client_ || *revoke_; }

int SecurityCommands::Run(bool json_output) const {
  if (*init_) {
    const std::vector<Identity> identities = InitProject(project_);
    if (json_output) {
      json list = json::array();
      for (const Identity& identity : identities) list.push_back(IdentityJson(identity));
      std::cout << json{{"project", project_}, {"identities", list}}.dump(2) << "\n";
    } else {
      std::cout << "project CA written to " << project_ << "/ca (keep its ca.key private)\n";
      for (const Identity& identity : identities) PrintIdentity(identity);
    }
    return 0;
  }
  if (*add_client_) {
    const Identity identity = AddClient(project_, name_, ParseClientRole(role_));
    if (json_output)
      std::cout << json{{"identity", IdentityJson(identity)}}.dump(2) << "\n";
    else
      PrintIdentity(identity);
    return 0;
  }
  const std::vector<std::filesystem::path> updated = Revoke(project_, name_);
  json folders = json::array();
  for (const std::filesystem::path& folder : updated) folders.push_back(folder.string());
  if (json_output) {
    std::cout << json{{"revoked", name_},
                      {"revocation_list_written_to", folders},
                      {"restart_foidd", true}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << name_ << " revoked; the revocation list is updated in " << folders.size()
              << " identity folders. Restart foidd for it to take effect.\n";
  }
  return 0;
}

}  // namespace foid::client::security
