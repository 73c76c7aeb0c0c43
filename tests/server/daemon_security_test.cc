// DDS Security end to end: `foid security init` writes a project CA and identities, foidd and
// foid authenticate with them, and the DDS permissions themselves decide who may submit. The
// real foid and foidd over loopback DDS, as in daemon_jobs_test.

#include <dds/dds.h>

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>
#include <vector>

#include "foid.h"  // generated from proto/foid.idl: to write a request as no foid client would
#include "proto/participant.h"
#include "tests/server/daemon_harness.h"
#include "tests/support/loopback_capture.h"
#include "tests/support/wait_until.h"

namespace foid::testing {
namespace {

using nlohmann::json;

constexpr int kExitNoDaemon = 5;
constexpr int kExitNotPermitted = 7;
// Long enough for a secured discovery and handshake on a loaded machine (they take ~0.1 s);
// a client that is never answered waits this long, so it stays short.
const std::string kShortTimeout = "4";

class DaemonSecurity : public ::testing::Test {
 protected:
  void SetUp() override {
    project_ = (daemon_.folder() / "project").string();
    const ProgramRun init = RunProgram({FOID_CLI, "security", "init", project_, "--json"});
    ASSERT_EQ(init.exit_code, 0) << init.out;
  }

  std::string Identity(const std::string& name) const { return project_ + "/" + name; }

  // foidd with the daemon identity; the harness's own participant is `harness_identity`.
  // (Cyclone 0.10 mixes up the permissions of participants of one process that have different
  // identities: a remote daemon then finds "Subject name is invalid". One identity a process.)
  void StartSecured(const std::string& harness_identity = "submitter") {
    daemon_.UseSecurity(Identity(harness_identity));
    daemon_.Start({"--security", Identity("daemon")});
  }

  // `foid ARGS --security DIR/NAME` (name empty: no --security at all).
  ProgramRun As(const std::string& name, std::vector<std::string> arguments) const {
    if (!name.empty()) arguments.insert(arguments.end(), {"--security", Identity(name)});
    return RunClient(arguments, daemon_.domain());
  }

  std::string SpecPath() const {
    return WriteSpec(daemon_.folder(), "simulate.json", ReadExample("simulate_alpha_0.9.json"));
  }

  // The job id of a submit as `name`, which must succeed.
  std::string Submit(const std::string& name) {
    const ProgramRun run = As(name, {"submit", SpecPath(), "--wait", "--json"});
    EXPECT_EQ(run.exit_code, 0) << run.out;
    return json::parse(run.out, nullptr, false).value("job", "");
  }

  int StoredJobs(const std::string& name) const {
    const ProgramRun run = As(name, {"list", "--json"});
    EXPECT_EQ(run.exit_code, 0) << run.out;
    return json::parse(run.out, nullptr, false).value("total", -1);
  }

  DaemonProcess daemon_;
  std::string project_;
};

TEST_F(DaemonSecurity, ASubmitterRunsAJobEndToEndAndItsResultIsFoidRuns) {
  StartSecured();
  const std::string spec = SpecPath();
  const ProgramRun served = As("submitter", {"submit", spec, "--wait", "--json"});
  ASSERT_EQ(served.exit_code, 0) << served.out << daemon_.Log();
  const ProgramRun local = RunProgram({FOID_CLI, "run", spec, "--json"});
  ASSERT_EQ(local.exit_code, 0);
  EXPECT_EQ(WithoutTimes(json::parse(served.out)), WithoutTimes(json::parse(local.out)));
}

TEST_F(DaemonSecurity, AViewerReadsEverythingButIsRefusedSubmitAndCancelWithExit7) {
  // Known from the viewer's own permissions: refused before any daemon is looked for.
  EXPECT_EQ(As("viewer", {"submit", SpecPath(), "--timeout", kShortTimeout}).exit_code,
            kExitNotPermitted);
  StartSecured();
  const std::string job = Submit("submitter");
  ASSERT_FALSE(job.empty());
  for (const std::vector<std::string>& read : std::vector<std::vector<std::string>>{
           {"health"}, {"status", job}, {"wait", job}, {"result", job}, {"list"}, {"query"}}) {
    const ProgramRun run = As("viewer", read);
    EXPECT_EQ(run.exit_code, 0) << read.front() << ": " << run.out;
  }
  const ProgramRun submit = As("viewer", {"submit", SpecPath(), "--json"});
  EXPECT_EQ(submit.exit_code, kExitNotPermitted) << submit.out;
  EXPECT_EQ(json::parse(submit.out, nullptr, false)["error"]["field"], "permissions");
  EXPECT_EQ(As("viewer", {"cancel", job}).exit_code, kExitNotPermitted);
  // prune and backup change what the daemon holds: control methods, a submitter's only.
  EXPECT_EQ(As("viewer", {"prune", "--older-than", "0", "--yes"}).exit_code, kExitNotPermitted);
  EXPECT_EQ(As("viewer", {"backup", "/tmp/never-written.sqlite"}).exit_code, kExitNotPermitted);
  EXPECT_EQ(StoredJobs("viewer"), 1);  // only the submitter's job
  // The job the viewer tried to cancel is untouched.
  const ProgramRun status = As("viewer", {"status", job, "--json"});
  EXPECT_EQ(json::parse(status.out, nullptr, false).value("state", ""), "done") << status.out;
  // A campaign on a rig: start (and add) change what foidd holds, a submitter's only; show
  // reads, a viewer's too.
  const std::string rig = std::string(FOID_EXAMPLES) + "/campaign_rig.json";
  EXPECT_EQ(As("viewer", {"campaign", "start", rig}).exit_code, kExitNotPermitted);
  const std::string signal = (daemon_.folder() / "round-1.csv").string();
  const ProgramRun started = As("submitter", {"campaign", "start", rig, "--out", signal, "--json"});
  ASSERT_EQ(started.exit_code, 0) << started.out;
  const std::string campaign = json::parse(started.out, nullptr, false).value("campaign", "");
  const std::string data = (daemon_.folder() / "data-1.csv").string();
  std::ofstream(data) << "t,u,y\n0,1,0.5\n0.05,1,0.6\n";
  EXPECT_EQ(As("viewer", {"campaign", "add", campaign, data}).exit_code, kExitNotPermitted);
  const ProgramRun shown = As("viewer", {"campaign", "show", campaign, "--json"});
  EXPECT_EQ(shown.exit_code, 0) << shown.out;
  EXPECT_EQ(json::parse(shown.out, nullptr, false)["steps"].size(), 1u) << shown.out;
}

TEST_F(DaemonSecurity, AClientWithoutCredentialsGetsNoAnswerAndReadsNoJob) {
  StartSecured();
  const std::string job = Submit("submitter");
  for (const std::vector<std::string>& call : std::vector<std::vector<std::string>>{
           {"health"}, {"list"}, {"status", job}, {"result", job}, {"submit", SpecPath()}}) {
    std::vector<std::string> arguments = call;
    arguments.insert(arguments.end(), {"--timeout", kShortTimeout});
    EXPECT_EQ(As("", arguments).exit_code, kExitNoDaemon) << call.front();
  }
  EXPECT_EQ(StoredJobs("submitter"), 1);
}

TEST_F(DaemonSecurity, AClientOfAnotherCaGetsNoAnswerAndReadsNoJob) {
  StartSecured();
  const std::string job = Submit("submitter");
  const std::string other = (daemon_.folder() / "other-project").string();
  ASSERT_EQ(RunProgram({FOID_CLI, "security", "init", other}).exit_code, 0);
  // A complete identity of its own CA, with the same names and roles as the project's.
  for (const std::vector<std::string>& call : std::vector<std::vector<std::string>>{
           {"list"}, {"status", job}, {"result", job}, {"submit", SpecPath()}}) {
    std::vector<std::string> arguments = call;
    arguments.insert(arguments.end(),
                     {"--timeout", kShortTimeout, "--security", other + "/submitter"});
    EXPECT_EQ(As("", arguments).exit_code, kExitNoDaemon) << call.front();
  }
  EXPECT_EQ(StoredJobs("submitter"), 1);
}

TEST_F(DaemonSecurity, ARevokedClientIsRefusedOnceTheDaemonRestarts) {
  StartSecured();
  ASSERT_EQ(
      RunProgram({FOID_CLI, "security", "add-client", project_, "alice", "--role", "submitter"})
          .exit_code,
      0);
  ASSERT_EQ(As("alice", {"health"}).exit_code, 0);
  const ProgramRun revoke =
      RunProgram({FOID_CLI, "security", "revoke", project_, "alice", "--json"});
  ASSERT_EQ(revoke.exit_code, 0) << revoke.out;
  EXPECT_EQ(json::parse(revoke.out)["revoked"], "alice");
  ASSERT_EQ(daemon_.Stop(), 0);
  StartSecured();
  EXPECT_EQ(As("alice", {"health", "--timeout", kShortTimeout}).exit_code, kExitNoDaemon);
  EXPECT_EQ(As("alice", {"submit", SpecPath(), "--timeout", kShortTimeout}).exit_code,
            kExitNoDaemon);
  EXPECT_EQ(StoredJobs("viewer"), 0);
  // Everyone else is still served; the name stays taken.
  EXPECT_EQ(As("submitter", {"health"}).exit_code, 0);
  EXPECT_NE(RunProgram({FOID_CLI, "security", "add-client", project_, "alice", "--role", "viewer"})
                .exit_code,
            0);
}

// A viewer that writes a submit straight onto foid_request (which its permissions let it
// publish on, for the reading methods) instead of foid_control: the daemon refuses it too.
TEST_F(DaemonSecurity, AViewersSubmitWrittenOnTheRequestTopicIsRefusedByTheDaemon) {
  StartSecured("viewer");
  const transport::Participant viewer(daemon_.domain(), Identity("viewer"));
  const dds_entity_t participant = viewer.handle();
  const dds_entity_t requests = dds_create_topic(participant, &foid_wire_Request_desc,
                                                 transport::kRequestTopic, nullptr, nullptr);
  const dds_entity_t replies = dds_create_topic(participant, &foid_wire_Reply_desc,
                                                transport::kReplyTopic, nullptr, nullptr);
  ASSERT_GT(requests, 0);
  ASSERT_GT(replies, 0);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  const dds_entity_t writer = dds_create_writer(participant, requests, qos, nullptr);
  const dds_entity_t reader = dds_create_reader(participant, replies, qos, nullptr);
  dds_delete_qos(qos);
  ASSERT_GT(writer, 0);
  ASSERT_GT(reader, 0);
  // The spec the viewer tries to submit, and a cancel of the submitter's job.
  const std::string job = Submit("submitter");
  std::string spec = ReadExample("simulate_alpha_0.9.json").dump();
  std::string cancel = json{{"job", job}}.dump();
  for (auto& [method, body] :
       std::vector<std::pair<std::string, std::string*>>{{"submit", &spec}, {"cancel", &cancel}}) {
    std::string request_id = "raw-viewer-" + method;
    std::string client_id = "raw-viewer";
    std::string method_text = method;
    std::string any_daemon;  // target: empty, any daemon
    foid_wire_Request sample{request_id.data(), client_id.data(), method_text.data(), body->data(),
                             any_daemon.data()};
    int status = -1;
    // Written again at each look until answered, as a client resends (the daemon may not have
    // matched this writer when the first copy went out).
    test_support::WaitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(20), [&] {
      void* samples[8] = {};
      dds_sample_info_t infos[8];
      const dds_return_t taken = dds_take(reader, samples, infos, 8, 8);
      for (int i = 0; i < taken; ++i) {
        const auto* reply = static_cast<const foid_wire_Reply*>(samples[i]);
        if (infos[i].valid_data && request_id == reply->request_id) status = reply->status;
      }
      if (taken > 0) dds_return_loan(reader, samples, taken);
      if (status >= 0) return true;
      const dds_return_t written = dds_write(writer, &sample);
      EXPECT_EQ(written, DDS_RETCODE_OK);
      return written != DDS_RETCODE_OK;
    }, std::chrono::milliseconds(300));
    EXPECT_EQ(status, static_cast<int>(transport::ReplyStatus::kNotPermitted)) << method;
  }
  EXPECT_EQ(StoredJobs("viewer"), 1);
  const ProgramRun status = As("viewer", {"status", job, "--json"});
  EXPECT_EQ(json::parse(status.out, nullptr, false).value("state", ""), "done") << status.out;
}

// What an eavesdropper on lo sees of a submit: the spec's text in the clear without security
// (which proves the capture sees the traffic), nowhere with it.
TEST_F(DaemonSecurity, TheLoopbackTrafficOfASecuredSubmitHoldsNoSpecText) {
  json spec = ReadExample("simulate_alpha_0.9.json");
  spec["noise_seed"] = 918273645;  // a marker no header or key carries by chance
  const std::string marker = "918273645";
  const std::string path = WriteSpec(daemon_.folder(), "marked.json", spec);
  {
    DaemonProcess plain;  // the same domain (this process's), before the secured daemon
    plain.Start();
    test_support::LoopbackCapture capture;
    if (!capture.Available()) GTEST_SKIP() << "capturing on lo needs CAP_NET_RAW";
    ASSERT_EQ(RunClient({"submit", path, "--wait", "--json"}, plain.domain()).exit_code, 0);
    capture.Stop();
    EXPECT_NE(capture.Bytes().find("\"noise_seed\":" + marker), std::string::npos)
        << "the plain submit's spec was not seen in " << capture.frames() << " frames";
  }
  StartSecured();
  test_support::LoopbackCapture capture;
  const ProgramRun run = As("submitter", {"submit", path, "--wait", "--json"});
  capture.Stop();
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_EQ(json::parse(run.out, nullptr, false).value("status", ""), "done") << run.out;
  const std::string seen = capture.Bytes();
  EXPECT_GT(capture.frames(), 10u);
  // Only the marker: lo also carries whatever else runs on this machine (other tests' plain
  // daemons), so common spec words prove nothing either way.
  EXPECT_EQ(seen.find(marker), std::string::npos);
}

}  // namespace
}  // namespace foid::testing
