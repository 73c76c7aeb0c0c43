#include "proto/security_qos.h"

#include <dlfcn.h>

#include <system_error>

#include <dds/dds.h>

#include "proto/dds_error.h"
#include "proto/security_files.h"

namespace foid::transport {
namespace {

namespace fs = std::filesystem;

constexpr const char* kAuthPlugin = "libdds_security_auth.so";

// file:URI of `name` in `folder`, after checking that it is there.
std::string FileUri(const fs::path& folder, const char* name) {
  const fs::path file = folder / name;
  std::error_code error;
  if (!fs::is_regular_file(file, error))
    throw SecurityConfigError("the DDS Security identity folder " + folder.string() + " has no " +
                              name +
                              " (an identity folder is written by `foid security init` or "
                              "`foid security add-client`)");
  return "file:" + fs::absolute(file).lexically_normal().string();
}

}  // namespace

fs::path SecurityPluginDirectory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&dds_create_participant), &info) == 0 ||
      info.dli_fname == nullptr)
    throw SecurityConfigError("cannot tell where libddsc was loaded from (dladdr failed)");
  const fs::path library_folder = fs::path(info.dli_fname).parent_path();
  for (const fs::path& folder : {library_folder / "libddsc0debian", library_folder}) {
    std::error_code error;
    if (fs::is_regular_file(folder / kAuthPlugin, error)) return folder;
  }
  throw SecurityConfigError(std::string("Cyclone DDS's security plugins (") + kAuthPlugin +
                            ") are neither in " + (library_folder / "libddsc0debian").string() +
                            " nor in " + library_folder.string());
}

Qos SecureParticipantQos(const fs::path& identity_folder) {
  namespace files = security_files;
  Qos qos(dds_create_qos());
  if (!qos) throw DdsError("dds_create_qos", DDS_RETCODE_OUT_OF_RESOURCES);
  const fs::path plugins = SecurityPluginDirectory();
  const auto set = [&qos](const char* name, const std::string& value) {
    dds_qset_prop(qos.get(), name, value.c_str());
  };
  struct Plugin {
    const char* property;  // dds.sec.<kind>.library
    const char* file;
    const char* suffix;  // init_<suffix> / finalize_<suffix>
  };
  for (const Plugin& plugin :
       {Plugin{"dds.sec.auth.library", "libdds_security_auth.so", "authentication"},
        Plugin{"dds.sec.access.library", "libdds_security_ac.so", "access_control"},
        Plugin{"dds.sec.crypto.library", "libdds_security_crypto.so", "crypto"}}) {
    const std::string prefix = plugin.property;
    set((prefix + ".path").c_str(), (plugins / plugin.file).string());
    set((prefix + ".init").c_str(), std::string("init_") + plugin.suffix);
    set((prefix + ".finalize").c_str(), std::string("finalize_") + plugin.suffix);
  }
  set("dds.sec.auth.identity_ca", FileUri(identity_folder, files::kIdentityCa));
  set("dds.sec.auth.identity_certificate", FileUri(identity_folder, files::kCertificate));
  set("dds.sec.auth.private_key", FileUri(identity_folder, files::kPrivateKey));
  // Cyclone's own name for the revocation list (it checks peers' certificates against it).
  set("org.eclipse.cyclonedds.sec.auth.crl", FileUri(identity_folder, files::kRevocations));
  set("dds.sec.access.permissions_ca", FileUri(identity_folder, files::kPermissionsCa));
  set("dds.sec.access.governance", FileUri(identity_folder, files::kGovernance));
  set("dds.sec.access.permissions", FileUri(identity_folder, files::kPermissions));
  return qos;
}

}  // namespace foid::transport
