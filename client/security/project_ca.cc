#include "client/security/project_ca.h"

#include <sys/stat.h>

#include <ctime>
#include <fstream>

#include "client/security/openssl_tool.h"
#include "core/invalid_argument.h"
#include "proto/security_files.h"

namespace foid::client::security {
namespace {

namespace fs = std::filesystem;
namespace files = transport::security_files;

constexpr int kValidDays = 3650;
constexpr const char* kCountry = "ZZ";  // ISO 3166's user-assigned code: no real country
constexpr const char* kOrganization = "foid";

// Names of the CA's own files, all in project/ca (openssl runs there: relative names).
constexpr const char* kCaFolder = "ca";
constexpr const char* kCaKey = "ca.key";
constexpr const char* kCaCertificate = "ca.pem";
constexpr const char* kCaConfig = "ca.cnf";
constexpr const char* kIssued = "certificates";  // NAME.pem: the certificates in force
constexpr const char* kRevoked = "revoked";      // NAME.pem: the revoked ones

// openssl ca's configuration. unique_subject = no lets a name's certificate be reissued.
constexpr const char* kConfigText =
    R"(# The foid project CA (written by `foid security init`; used by openssl ca).
[ ca ]
default_ca = foid_ca

[ foid_ca ]
database = index.txt
new_certs_dir = issued
certificate = ca.pem
private_key = ca.key
serial = serial
crlnumber = crlnumber
default_md = sha256
default_days = 3650
default_crl_days = 3650
policy = foid_policy
unique_subject = no
copy_extensions = none
x509_extensions = identity_extensions

[ foid_policy ]
countryName = optional
organizationName = optional
commonName = supplied

[ identity_extensions ]
basicConstraints = critical, CA:FALSE

[ req ]
distinguished_name = request_name

[ request_name ]

[ ca_extensions ]
basicConstraints = critical, CA:TRUE
# digitalSignature: the CA also signs the governance and permissions (S/MIME).
keyUsage = critical, digitalSignature, keyCertSign, cRLSign
subjectKeyIdentifier = hash
)";

void WriteText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

void MakePrivateFolder(const fs::path& folder) {
  fs::create_directories(folder);
  fs::permissions(folder, fs::perms::owner_all, fs::perm_options::replace);
}

void CheckName(const std::string& name) {
  const bool well_formed =
      !name.empty() && name.size() <= 64 && name != kCaFolder && name.front() != '.' &&
      name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") ==
          std::string::npos;
  if (!well_formed)
    throw InvalidArgument("NAME",
                          "must be 1 to 64 letters, digits, '.', '_' or '-', not "
                          "starting with '.' and not \"ca\" (got \"" +
                              name + "\")");
}

fs::path CaFolder(const fs::path& project) {
  const fs::path folder = project / kCaFolder;
  if (!fs::is_regular_file(folder / kCaKey))
    throw InvalidArgument("DIR", project.string() + " holds no project CA (" +
                                     (folder / kCaKey).string() +
                                     "): run `foid security init` first");
  return folder;
}

void CopyInto(const fs::path& from, const fs::path& to) {
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

std::string Subject(const std::string& name) {
  return std::string("C=") + kCountry + ",O=" + kOrganization + ",CN=" + name;
}

Identity Issue(const fs::path& project, const fs::path& ca, const std::string& name, Role role) {
  const fs::path folder = project / name;
  if (fs::exists(folder) || fs::exists(ca / kIssued / (name + ".pem")) ||
      fs::exists(ca / kRevoked / (name + ".pem")))
    throw InvalidArgument("NAME", "an identity named \"" + name + "\" was already issued in " +
                                      project.string() + " (choose another name)");
  MakePrivateFolder(folder);
  // Relative to ca/, where openssl runs.
  const std::string own = "../" + name + "/";
  const std::string request = "requests/" + name + ".csr";
  RunOpenssl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-out",
              own + files::kPrivateKey},
             ca);
  fs::permissions(folder / files::kPrivateKey, fs::perms::owner_read | fs::perms::owner_write,
                  fs::perm_options::replace);
  RunOpenssl(
      {"req", "-config", kCaConfig, "-new", "-key", own + files::kPrivateKey, "-subj",
       std::string("/C=") + kCountry + "/O=" + kOrganization + "/CN=" + name, "-out", request},
      ca);
  RunOpenssl({"ca", "-batch", "-config", kCaConfig, "-notext", "-in", request, "-out",
              std::string(kIssued) + "/" + name + ".pem"},
             ca);
  CopyInto(ca / kIssued / (name + ".pem"), folder / files::kCertificate);

  Identity identity{name, role, folder, Subject(name)};
  const std::string permissions = "permissions/" + name + ".xml";
  WriteText(ca / permissions,
            PermissionsXml(name, identity.subject, role, std::time(nullptr), kValidDays));
  RunOpenssl({"smime", "-sign", "-text", "-in", permissions, "-out", own + files::kPermissions,
              "-signer", kCaCertificate, "-inkey", kCaKey},
             ca);
  CopyInto(ca / kCaCertificate, folder / files::kIdentityCa);
  CopyInto(ca / kCaCertificate, folder / files::kPermissionsCa);
  CopyInto(ca / files::kGovernance, folder / files::kGovernance);
  CopyInto(ca / files::kRevocations, folder / files::kRevocations);
  return identity;
}

void WriteRevocationList(const fs::path& ca) {
  RunOpenssl({"ca", "-batch", "-config", kCaConfig, "-gencrl", "-out", files::kRevocations}, ca);
}

}  // namespace

std::vector<Identity> InitProject(const fs::path& project) {
  const fs::path ca = project / kCaFolder;
  if (fs::exists(ca))
    throw InvalidArgument("DIR", project.string() + " already holds a project CA (" + ca.string() +
                                     "); add identities with `foid security "
                                     "add-client`");
  MakePrivateFolder(ca);
  for (const char* sub : {kIssued, kRevoked, "issued", "requests", "permissions"})
    fs::create_directories(ca / sub);
  WriteText(ca / kCaConfig, kConfigText);
  WriteText(ca / "index.txt", "");
  WriteText(ca / "serial", "1000\n");
  WriteText(ca / "crlnumber", "1000\n");
  RunOpenssl(
      {"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-out", kCaKey},
      ca);
  fs::permissions(ca / kCaKey, fs::perms::owner_read | fs::perms::owner_write,
                  fs::perm_options::replace);
  RunOpenssl({"req", "-config", kCaConfig, "-new", "-x509", "-key", kCaKey, "-sha256", "-days",
              std::to_string(kValidDays), "-subj",
              std::string("/C=") + kCountry + "/O=" + kOrganization + "/CN=foid project CA",
              "-extensions", "ca_extensions", "-out", kCaCertificate},
             ca);
  WriteText(ca / "governance.xml", GovernanceXml());
  RunOpenssl({"smime", "-sign", "-text", "-in", "governance.xml", "-out", files::kGovernance,
              "-signer", kCaCertificate, "-inkey", kCaKey},
             ca);
  WriteRevocationList(ca);
  std::vector<Identity> identities;
  for (const auto& [name, role] :
       {std::pair{"daemon", Role::kDaemon}, std::pair{"submitter", Role::kSubmitter},
        std::pair{"viewer", Role::kViewer}})
    identities.push_back(Issue(project, ca, name, role));
  return identities;
}

Identity AddClient(const fs::path& project, const std::string& name, Role role) {
  CheckName(name);
  return Issue(project, CaFolder(project), name, role);
}

std::vector<fs::path> Revoke(const fs::path& project, const std::string& name) {
  CheckName(name);
  const fs::path ca = CaFolder(project);
  const fs::path issued = ca / kIssued / (name + ".pem");
  if (!fs::is_regular_file(issued))
    throw InvalidArgument(
        "NAME", fs::exists(ca / kRevoked / (name + ".pem"))
                    ? "\"" + name + "\" is already revoked"
                    : "no identity named \"" + name + "\" was issued in " + project.string());
  RunOpenssl(
      {"ca", "-batch", "-config", kCaConfig, "-revoke", std::string(kIssued) + "/" + name + ".pem"},
      ca);
  fs::rename(issued, ca / kRevoked / (name + ".pem"));
  WriteRevocationList(ca);
  // Every identity still in force gets the new list (the daemon's is the one that matters).
  std::vector<fs::path> updated;
  for (const fs::directory_entry& entry : fs::directory_iterator(ca / kIssued)) {
    const fs::path folder = project / entry.path().stem();
    if (!fs::is_directory(folder)) continue;  // handed away and removed here
    CopyInto(ca / files::kRevocations, folder / files::kRevocations);
    updated.push_back(folder);
  }
  return updated;
}

}  // namespace foid::client::security
