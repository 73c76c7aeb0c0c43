// foidd --http end to end: the real foidd, real jobs through the real `foid` client, and
// /metrics read by an independent Prometheus text parser; the bearer token; and hostile HTTP
// (oversize, malformed, writes) refused with 4xx while foidd keeps answering over DDS.

#include <filesystem>

#include <gtest/gtest.h>

#include "server/time_format.h"
#include "tests/server/daemon_harness.h"
#include "tests/server/http_exchange.h"
#include "tests/server/prometheus_text_parser.h"
#include "tests/support/wait_until.h"

namespace foid::testing {
namespace {

using nlohmann::json;

constexpr const char* kToken = "Xq7-tokenfortests_0123456789";

int StartWithHttp(DaemonProcess& daemon, std::vector<std::string> extra = {}) {
  std::vector<std::string> arguments = {"--http", "127.0.0.1:0"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  daemon.Start(arguments);
  const int port = HttpPortInLog(daemon.Log());
  EXPECT_GT(port, 0) << daemon.Log();
  return port;
}

PrometheusScrape Scrape(int port) {
  const HttpAnswer answer = GetHttp(port, "/metrics");
  EXPECT_EQ(answer.status, 200) << answer.body;
  EXPECT_EQ(answer.headers.at("content-type"), "text/plain; version=0.0.4; charset=utf-8");
  return ParsePrometheusText(answer.body);
}

double ValueOr0(const PrometheusScrape& scrape, const std::string& name,
                const std::map<std::string, std::string>& labels = {}) {
  return scrape.Value(name, labels).value_or(0);
}

std::string SubmitAndWait(const DaemonProcess& daemon, const std::string& spec_path) {
  const ProgramRun run = RunClient({"submit", spec_path, "--wait", "--json"}, daemon.domain());
  EXPECT_EQ(run.exit_code, 0) << run.out;
  return json::parse(run.out)["job"].get<std::string>();
}

TEST(DaemonHttp, MetricsAreWellFormedAndFollowRealJobs) {
  DaemonProcess daemon;
  const int port = StartWithHttp(daemon);
  const PrometheusScrape before = Scrape(port);
  // The conventions: foid_ names, HELP and TYPE for each, units and _total in the names.
  for (const auto& [name, family] : before.families) {
    EXPECT_EQ(name.rfind("foid_", 0), 0u) << name;
    EXPECT_FALSE(family.help.empty()) << name;
    EXPECT_EQ(family.type == "counter", name.ends_with("_total")) << name;
    if (family.type == "histogram") {
      EXPECT_TRUE(name.ends_with("_seconds")) << name;
    }
  }
  for (const char* family : {"foid_jobs", "foid_queue_length", "foid_unit_duration_seconds",
                             "foid_job_duration_seconds", "foid_worker_restarts_total",
                             "foid_requests_total", "foid_request_duration_seconds",
                             "foid_database_size_bytes"})
    EXPECT_TRUE(before.families.count(family)) << family;
  EXPECT_EQ(before.Value("foid_jobs", {{"state", "done"}}), 0.0);
  EXPECT_EQ(before.Value("foid_workers"), 2.0);
  EXPECT_FALSE(before.Value("foid_jobs_ended_total", {{"state", "done"}}));

  // A design job: one unit, done.
  const std::string design = std::string(FOID_EXAMPLES) + "/design_alpha_1.0.json";
  const std::string job = SubmitAndWait(daemon, design);
  const json status = daemon.Call("status", json{{"job", job}}.dump()).body;
  // A reply is counted just after it is sent, so the client may read it a moment before.
  PrometheusScrape after;
  ASSERT_TRUE(test_support::WaitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(30), [&] {
    after = Scrape(port);
    return ValueOr0(after, "foid_requests_total", {{"method", "status"}, {"status", "ok"}}) >= 1;
  }));
  EXPECT_EQ(after.Value("foid_jobs", {{"state", "done"}}), 1.0);
  EXPECT_EQ(after.Value("foid_queue_length"), 0.0);
  EXPECT_EQ(after.Value("foid_jobs_ended_total", {{"state", "done"}}), 1.0);
  EXPECT_EQ(after.Value("foid_job_duration_seconds_count", {{"state", "done"}}), 1.0);
  // Its duration is the store's finished_at − started_at, which `status` prints in ISO form
  // to the microsecond.
  const double run_seconds = server::ParseUtc(status["finished_at"], "finished_at") -
                             server::ParseUtc(status["started_at"], "started_at");
  EXPECT_NEAR(after.Value("foid_job_duration_seconds_sum", {{"state", "done"}}).value_or(-1),
              run_seconds, 2e-3);
  EXPECT_EQ(after.Value("foid_unit_duration_seconds_count", {{"outcome", "completed"}}), 1.0);
  EXPECT_GE(ValueOr0(after, "foid_requests_total", {{"method", "submit"}, {"status", "ok"}}), 1.0);
  EXPECT_GE(ValueOr0(after, "foid_requests_total", {{"method", "status"}, {"status", "ok"}}), 1.0);
  // A histogram's _count is how many requests it observed, not a time: latencies are measured
  // in bench/http_bench.sh and bench/results.md, never asserted.
  EXPECT_GE(ValueOr0(after, "foid_request_duration_seconds_count", {{"method", "submit"}}), 1.0);
  const double database_bytes = after.Value("foid_database_size_bytes").value_or(-1);
  EXPECT_GT(database_bytes, 0);
  EXPECT_EQ(std::fmod(database_bytes, 4096.0), 0.0);  // whole SQLite pages

  // A long experiment cancelled while it runs: its units' workers are killed and restart.
  json spec = ReadExample("paper_experiment_alpha_0.9.json");
  spec["experiment"] = {{"runs", 2000}, {"seed", 3}, {"power_bounds", {10, 1000}}};
  const ProgramRun submitted =
      RunClient({"submit", WriteSpec(daemon.folder(), "long.json", spec), "--json"}, daemon.domain());
  const std::string long_job = json::parse(submitted.out)["job"].get<std::string>();
  ASSERT_TRUE(test_support::WaitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(60),
                                      [&] { return ValueOr0(Scrape(port), "foid_workers_busy") >= 1; }));
  ASSERT_EQ(RunClient({"cancel", long_job}, daemon.domain()).exit_code, 0);
  PrometheusScrape cancelled;
  ASSERT_TRUE(test_support::WaitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(60), [&] {
    cancelled = Scrape(port);
    return ValueOr0(cancelled, "foid_worker_restarts_total", {{"reason", "cancelled"}}) >= 1;
  }));
  EXPECT_EQ(cancelled.Value("foid_jobs", {{"state", "cancelled"}}), 1.0);
  EXPECT_EQ(cancelled.Value("foid_jobs_ended_total", {{"state", "cancelled"}}), 1.0);
  EXPECT_EQ(ValueOr0(cancelled, "foid_unit_duration_seconds_count", {{"outcome", "cancelled"}}),
            ValueOr0(cancelled, "foid_worker_restarts_total", {{"reason", "cancelled"}}));
  EXPECT_EQ(cancelled.Value("foid_jobs_ended_total", {{"state", "done"}}), 1.0);
}

TEST(DaemonHttp, WithATokenEveryRequestMustCarryIt) {
  DaemonProcess daemon;
  const int port = StartWithHttp(daemon, {"--http-token", kToken});
  const HttpAnswer bare = GetHttp(port, "/metrics");
  EXPECT_EQ(bare.status, 401);
  EXPECT_EQ(bare.headers.count("www-authenticate"), 1u);
  EXPECT_EQ(bare.body.find("foid_jobs"), std::string::npos);
  EXPECT_EQ(GetHttp(port, "/", std::string("Bearer ") + kToken + "x").status, 401);
  EXPECT_EQ(GetHttp(port, "/api/jobs", "Bearer wrong").status, 401);
  EXPECT_EQ(GetHttp(port, "/metrics", std::string("Bearer ") + kToken).status, 200);
  EXPECT_EQ(GetHttp(port, "/api/jobs", std::string("Bearer ") + kToken).status, 200);
  // A browser's Basic credentials with the token as the password ("user:" + kToken).
  EXPECT_EQ(GetHttp(port, "/", "Basic dXNlcjpYcTctdG9rZW5mb3J0ZXN0c18wMTIzNDU2Nzg5").status, 200);
  EXPECT_EQ(GetHttp(port, "/", "Basic dXNlcjp3cm9uZw==").status, 401);  // "user:wrong"
}

TEST(DaemonHttp, RefusesAddressesBeyondLoopbackWithoutAToken) {
  DaemonProcess daemon;  // for its folder only
  const std::string db = (daemon.folder() / "x.sqlite").string();
  EXPECT_EQ(RunProgram({FOIDD, "--db", db, "--http", "0.0.0.0:0"}).exit_code, 2);
  EXPECT_EQ(RunProgram({FOIDD, "--db", db, "--http", "127.0.0.1:99999"}).exit_code, 2);
  EXPECT_EQ(RunProgram({FOIDD, "--db", db, "--http", "127.0.0.1:0", "--http-token", "short"}).exit_code, 2);
  EXPECT_EQ(RunProgram({FOIDD, "--db", db, "--http-token", kToken}).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(db));  // refused before anything was opened
}

TEST(DaemonHttp, HostileRequestsGet4xxAndFoiddKeepsAnswering) {
  DaemonProcess daemon;
  const int port = StartWithHttp(daemon);
  const std::string host = "Host: 127.0.0.1\r\n";
  struct Case {
    std::string name, request;
    int status;
  };
  const std::vector<Case> cases{
      {"one header of 20 KiB", "GET / HTTP/1.1\r\n" + host + "X-Big: " + std::string(20000, 'a') + "\r\n\r\n", 431},
      {"4000 small headers", "GET / HTTP/1.1\r\n" + host + [] {
         std::string many;
         for (int k = 0; k < 4000; ++k) many += "X-" + std::to_string(k) + ": a\r\n";
         return many;
       }() + "\r\n", 431},
      {"an endless head", "GET / HTTP/1.1\r\n" + host + std::string(1 << 20, 'a'), 431},
      {"a URI of 10 KB", "GET /" + std::string(10000, 'a') + " HTTP/1.1\r\n" + host + "\r\n", 414},
      {"a bad path", "GET /etc/passwd HTTP/1.1\r\n" + host + "\r\n", 404},
      {"a path outside the tree", "GET /../../etc/passwd HTTP/1.1\r\n" + host + "\r\n", 404},
      {"a report of no job", "GET /jobs/0123456789abcdef/report HTTP/1.1\r\n" + host + "\r\n", 404},
      {"a report of a bad id", "GET /jobs/'%3Cscript%3E/report HTTP/1.1\r\n" + host + "\r\n", 404},
      {"a bad query", "GET /api/jobs?limit=-5 HTTP/1.1\r\n" + host + "\r\n", 400},
      {"POST with a body", "POST /api/jobs HTTP/1.1\r\n" + host + "Content-Length: 1000000\r\n\r\n" + std::string(1000, 'x'), 405},
      {"DELETE", "DELETE /jobs/0123456789abcdef HTTP/1.1\r\n" + host + "\r\n", 405},
      {"GET with a body", "GET /metrics HTTP/1.1\r\n" + host + "Content-Length: 5\r\n\r\nhello", 413},
      {"GET chunked", "GET /metrics HTTP/1.1\r\n" + host + "Transfer-Encoding: chunked\r\n\r\n5\r\nhello\r\n0\r\n\r\n", 413},
      {"a malformed request line", "BLAH\r\n\r\n", 400},
      {"a TLS hello", std::string("\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03\r\n\r\n", 15), 400},
  };
  for (const Case& test : cases) {
    SCOPED_TRACE(test.name);
    const HttpAnswer answer = ExchangeHttp(port, test.request);
    EXPECT_EQ(answer.status, test.status) << answer.body;
  }
  // Still serving, over HTTP and over DDS.
  EXPECT_EQ(GetHttp(port, "/api/health").status, 200);
  EXPECT_EQ(daemon.Call("health", "{}").status, 0);
  EXPECT_TRUE(daemon.Running());
  // A HEAD is a GET without the body.
  const HttpAnswer head = ExchangeHttp(port, "HEAD /metrics HTTP/1.1\r\n" + host + "\r\n");
  EXPECT_EQ(head.status, 200);
  EXPECT_TRUE(head.body.empty());
}

}  // namespace
}  // namespace foid::testing
