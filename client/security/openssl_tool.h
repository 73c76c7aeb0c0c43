#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace foid::client::security {

/// The openssl command failed or could not be started; what() names the command line and
/// carries its stderr.
class OpensslError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `openssl arguments...` in `working_folder` (so that its configuration can name files
/// relatively, whatever characters the project folder's path holds) and waits for it. Its
/// stdout is discarded, its stderr kept for the error. Throws OpensslError unless it exits 0.
void RunOpenssl(const std::vector<std::string>& arguments,
                const std::filesystem::path& working_folder);

}  // namespace foid::client::security
