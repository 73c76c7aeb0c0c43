#include "server/daemon_id.h"

#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "core/invalid_argument.h"

namespace foid::server {

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "localhost";
  return name;
}

std::string DefaultDaemonId(const std::string& database_path) {
  std::error_code error;
  std::filesystem::path path = std::filesystem::weakly_canonical(database_path, error);
  if (error) path = std::filesystem::absolute(database_path);
  std::uint32_t hash = 2166136261u;  // FNV-1a: fixed, so the id survives upgrades of foidd
  for (const unsigned char c : path.string()) hash = (hash ^ c) * 16777619u;
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "-%08x", static_cast<unsigned>(hash));
  std::string id;
  for (const char c : HostName())  // a host name is [A-Za-z0-9.-] already; keep the id safe
    id += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return id + suffix;
}

void CheckDaemonId(const std::string& id) {
  bool valid = !id.empty() && id.size() <= 128;
  for (const char c : id)
    valid = valid && (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-');
  Require(valid, "--daemon-id", "must be 1 to 128 characters of A-Z a-z 0-9 . _ - (got \"" + id + "\")");
}

}  // namespace foid::server
