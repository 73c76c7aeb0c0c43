#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace foid::client::security {

/// `foid security init DIR | add-client DIR NAME --role R | revoke DIR NAME`, declared on
/// the client's CLI11 app. Keep the object alive until the command has run.
class SecurityCommands {
 public:
  explicit SecurityCommands(CLI::App& app);

  /// True if the command line chose one of these commands.
  bool Selected() const;
  /// Runs the chosen command, prints what it wrote (text, or JSON with the global --json) and
  /// returns the exit code. Throws InvalidArgument for bad input, OpensslError if openssl fails.
  int Run(bool json_output) const;

 private:
  CLI::App* init_ = nullptr;
  CLI::App* add_client_ = nullptr;
  CLI::App* revoke_ = nullptr;
  std::string project_;
  std::string name_;
  std::string role_;
};

}  // namespace foid::client::security
