// `foid security`'s CA and identity folders, checked by openssl itself (verify, smime -verify,
// pkey), the independent reader of what the unit writes.

#include "client/security/project_ca.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "client/security/openssl_tool.h"
#include "core/invalid_argument.h"
#include "proto/security_files.h"
#include "tests/support/temp_directory.h"

namespace foid::client::security {
namespace {

namespace files = transport::security_files;
namespace fs = std::filesystem;

struct Shell {
  int status = -1;
  std::string out;  // stdout and stderr
};

// `command` through /bin/sh (the paths are mkdtemp's: no characters that need quoting).
Shell RunShell(const std::string& command) {
  Shell shell;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return shell;
  char buffer[4096];
  std::size_t got = 0;
  while ((got = fread(buffer, 1, sizeof buffer, pipe)) > 0) shell.out.append(buffer, got);
  shell.status = pclose(pipe);
  return shell;
}

// openssl verify of NAME's certificate against the CA and its current CRL.
Shell Verify(const fs::path& project, const std::string& name) {
  return RunShell("openssl verify -CAfile " + (project / "ca/ca.pem").string() +
                  " -crl_check -CRLfile " + (project / "ca" / files::kRevocations).string() + " " +
                  (project / name / files::kCertificate).string());
}

std::string ReadFile(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

template <typename Call>
std::string FieldOfInvalidArgument(Call call) {
  try {
    call();
  } catch (const InvalidArgument& error) {
    return error.field();
  }
  return "(nothing thrown)";
}

class ProjectCa : public ::testing::Test {
 protected:
  void SetUp() override { identities_ = InitProject(project()); }
  fs::path project() const { return folder_.path() / "project"; }

  test_support::TempDirectory folder_{"foid-project-ca-test"};
  std::vector<Identity> identities_;
};

TEST_F(ProjectCa, InitIssuesTheDaemonSubmitterAndViewerSignedByTheCa) {
  ASSERT_EQ(identities_.size(), 3u);
  EXPECT_EQ(identities_[0].name, "daemon");
  EXPECT_EQ(identities_[1].role, Role::kSubmitter);
  EXPECT_EQ(identities_[2].subject, "C=ZZ,O=foid,CN=viewer");
  for (const Identity& identity : identities_) {
    EXPECT_EQ(identity.folder, project() / identity.name);
    for (const char* file :
         {files::kIdentityCa, files::kCertificate, files::kPrivateKey, files::kPermissionsCa,
          files::kGovernance, files::kPermissions, files::kRevocations})
      EXPECT_TRUE(fs::is_regular_file(identity.folder / file)) << identity.name << " " << file;
    const Shell verify = Verify(project(), identity.name);
    EXPECT_EQ(verify.status, 0) << verify.out;
    const Shell subject = RunShell("openssl x509 -noout -subject -in " +
                                   (identity.folder / files::kCertificate).string());
    EXPECT_NE(subject.out.find("C = ZZ, O = foid, CN = " + identity.name), std::string::npos)
        << subject.out;
    const Shell key = RunShell("openssl pkey -noout -text -in " +
                               (identity.folder / files::kPrivateKey).string());
    EXPECT_NE(key.out.find("prime256v1"), std::string::npos) << key.out;
    struct stat mode {};
    ASSERT_EQ(stat((identity.folder / files::kPrivateKey).c_str(), &mode), 0);
    EXPECT_EQ(mode.st_mode & 0777, 0600u);
    // The permissions verify against the CA and grant this identity's subject.
    const Shell permissions =
        RunShell("openssl smime -verify -in " + (identity.folder / files::kPermissions).string() +
                 " -CAfile " + (identity.folder / files::kPermissionsCa).string());
    EXPECT_EQ(permissions.status, 0) << permissions.out;
    EXPECT_NE(permissions.out.find("<subject_name>" + identity.subject + "</subject_name>"),
              std::string::npos);
  }
  const Shell governance =
      RunShell("openssl smime -verify -in " + (project() / "daemon" / files::kGovernance).string() +
               " -CAfile " + (project() / "ca/ca.pem").string());
  EXPECT_EQ(governance.status, 0) << governance.out;
  EXPECT_NE(governance.out.find("<allow_unauthenticated_participants>false"), std::string::npos);
}

TEST_F(ProjectCa, ASecondInitOfTheSameFolderIsRefusedNamingDir) {
  EXPECT_EQ(FieldOfInvalidArgument([&] { InitProject(project()); }), "DIR");
}

TEST_F(ProjectCa, AddClientRefusesMalformedAndTakenNames) {
  for (const std::string& name : std::vector<std::string>{"", "ca", ".hidden", "a/b", "../up",
                                                          "with space", std::string(65, 'x')})
    EXPECT_EQ(FieldOfInvalidArgument([&] { AddClient(project(), name, Role::kViewer); }), "NAME")
        << name;
  EXPECT_EQ(FieldOfInvalidArgument([&] { AddClient(project(), "viewer", Role::kViewer); }), "NAME");
  EXPECT_EQ(
      FieldOfInvalidArgument([&] { AddClient(folder_.path() / "none", "bob", Role::kViewer); }),
      "DIR");
  const Identity bob = AddClient(project(), "bob-2.x_y", Role::kSubmitter);
  EXPECT_EQ(Verify(project(), bob.name).status, 0);
}

TEST_F(ProjectCa, RevokeListsTheCertificateInTheCrlOfEveryIdentityInForce) {
  AddClient(project(), "alice", Role::kViewer);
  ASSERT_EQ(Verify(project(), "alice").status, 0);
  const std::vector<fs::path> updated = Revoke(project(), "alice");
  EXPECT_EQ(updated.size(), 3u);  // daemon, submitter, viewer
  const Shell alice = Verify(project(), "alice");
  EXPECT_NE(alice.status, 0);
  EXPECT_NE(alice.out.find("certificate revoked"), std::string::npos) << alice.out;
  EXPECT_EQ(Verify(project(), "viewer").status, 0);
  const std::string list = ReadFile(project() / "ca" / files::kRevocations);
  for (const char* name : {"daemon", "submitter", "viewer"})
    EXPECT_EQ(ReadFile(project() / name / files::kRevocations), list) << name;
  EXPECT_EQ(FieldOfInvalidArgument([&] { Revoke(project(), "alice"); }), "NAME");
  EXPECT_EQ(FieldOfInvalidArgument([&] { Revoke(project(), "nobody"); }), "NAME");
  EXPECT_EQ(FieldOfInvalidArgument([&] { AddClient(project(), "alice", Role::kViewer); }), "NAME");
}

TEST(OpensslTool, AFailureNamesTheCommandAndCarriesItsStderr) {
  const test_support::TempDirectory folder("foid-openssl-tool-test");
  try {
    RunOpenssl({"x509", "-in", "missing.pem"}, folder.path());
    FAIL() << "no error";
  } catch (const OpensslError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("`openssl x509 -in missing.pem`"), std::string::npos) << text;
    EXPECT_NE(text.find("exit status"), std::string::npos) << text;
    EXPECT_NE(text.find("missing.pem"), text.rfind("missing.pem")) << text;  // stderr too
  }
}

}  // namespace
}  // namespace foid::client::security
