#pragma once

// The one temporary-folder helper of the tests.

#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace foid::test_support {

/// A fresh directory under the system temp dir (TMPDIR), removed with everything in it when
/// this goes. `prefix` names it after its test ("foid-store" → /tmp/foid-store-a1B2c3).
class TempDirectory {
 public:
  explicit TempDirectory(const std::string& prefix = "foid-test") {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp " + pattern);
    path_ = pattern;
  }
  ~TempDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDirectory(const TempDirectory&) = delete;
  TempDirectory& operator=(const TempDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// A path inside the directory.
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace foid::test_support
