#pragma once

// A small tmpfs mounted for a test (needs root, as the tests run here and in CI), and a ballast
// file that fills it to the last byte: a real full disk, with ENOSPC from the kernel.

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace foid::test_support {

/// True under CI=true: a test whose environment is missing must fail there, not skip.
inline bool RunningOnCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

/// `mount -t tmpfs -o size=BYTES tmpfs FOLDER` (FOLDER created) for the life of the object.
/// mounted() is false, with refusal() saying why, when the kernel refuses (no CAP_SYS_ADMIN).
class SmallDisk {
 public:
  SmallDisk(std::filesystem::path folder, long long size_bytes) : folder_(std::move(folder)) {
    std::filesystem::create_directories(folder_);
    const std::string options = "size=" + std::to_string(size_bytes);
    if (mount("tmpfs", folder_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) != 0) {
      refusal_ = "mount -t tmpfs -o " + options + " on " + folder_.string() + ": " +
                 std::strerror(errno) + " (the disk-full tests need root)";
      return;
    }
    mounted_ = true;
  }
  ~SmallDisk() {
    // Lazily: a file that some process still holds open must not leave the mount behind.
    if (mounted_) umount2(folder_.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;

  bool mounted() const { return mounted_; }
  const std::string& refusal() const { return refusal_; }
  const std::filesystem::path& folder() const { return folder_; }
  std::string File(const std::string& name) const { return (folder_ / name).string(); }

 private:
  std::filesystem::path folder_;
  bool mounted_ = false;
  std::string refusal_;
};

/// Writes `path` until the file system has no byte left (ENOSPC at a one-byte write) and
/// returns the bytes written; remove the file to give the space back.
inline long long FillToTheEdge(const std::string& path) {
  const int descriptor = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (descriptor < 0) return -1;
  long long written = 0;
  std::vector<char> chunk(1 << 16, 'x');
  // Large chunks while they fit, then ever smaller ones down to a single byte.
  for (std::size_t size = chunk.size(); size >= 1; size /= 2) {
    while (true) {
      const ssize_t wrote = write(descriptor, chunk.data(), size);
      if (wrote <= 0) break;
      written += wrote;
    }
  }
  close(descriptor);
  return written;
}

}  // namespace foid::test_support
