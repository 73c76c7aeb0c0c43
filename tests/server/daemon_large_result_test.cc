// The limits agree end to end: a simulate job whose result is far larger than one worker
// frame (4 MiB), one stored piece (1 MiB) and one reply (4 MiB) runs through foidd and comes
// back whole. The default size, 1.2·10^6 samples (~83 MB of JSON), is above the 64 MiB single
// frame that used to fail; FOID_LARGE_RESULT_SAMPLES=10000000 runs the largest simulate the
// parser accepts (docs/limits-and-faults.md "Limits", "Large results").

#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"

namespace foid::testing {
namespace {

using nlohmann::json;

long long SampleCount() {
  const char* text = std::getenv("FOID_LARGE_RESULT_SAMPLES");
  return text != nullptr && *text != '\0' ? std::atoll(text) : 1'200'000;
}

json LargeSimulation() {
  json spec = ReadExample("simulate_alpha_0.9.json");
  spec["samples"] = SampleCount();
  spec["simulation"] = {{"method", "exact"}};  // the exact recursion: the size is the point
  return spec;
}

TEST(DaemonLargeResult, ResultThroughFoiddEqualsFoidRun) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string spec = WriteSpec(daemon.folder(), "large.json", LargeSimulation());

  const ProgramRun submitted = RunClient({"submit", spec, "--json"}, daemon.domain());
  ASSERT_EQ(submitted.exit_code, 0) << submitted.out << daemon.Log();
  const std::string job = json::parse(submitted.out)["job"].get<std::string>();
  const ProgramRun waited = RunClient({"wait", job, "--json"}, daemon.domain());
  ASSERT_EQ(waited.exit_code, 0) << daemon.Log();
  const ProgramRun fetched = RunClient({"result", job, "--json"}, daemon.domain());
  ASSERT_EQ(fetched.exit_code, 0) << daemon.Log();
  const ProgramRun local = RunProgram({FOID_CLI, "run", spec, "--json"});
  ASSERT_EQ(local.exit_code, 0);

  const json served = json::parse(fetched.out);
  EXPECT_EQ(served["job"], job);
  EXPECT_EQ(served["result"]["simulation"]["y"].size(), static_cast<std::size_t>(SampleCount()));
  // Compared as documents and as the text each prints (the same dump of the same numbers).
  const json in_process = json::parse(local.out);
  EXPECT_TRUE(WithoutTimes(served) == WithoutTimes(in_process));
  EXPECT_TRUE(WithoutTimes(json::parse(waited.out)) == WithoutTimes(in_process));
}

TEST(DaemonLargeResult, EveryResultReplyIsOnePageOfAtMostFourMebibytes) {
  DaemonProcess daemon;
  daemon.Start();
  json spec = LargeSimulation();
  spec["samples"] = 200'000;  // ~14 MB: a few pages suffice to check the page protocol
  const std::string path = WriteSpec(daemon.folder(), "paged.json", spec);
  const ProgramRun submitted = RunClient({"submit", path, "--wait", "--json"}, daemon.domain());
  ASSERT_EQ(submitted.exit_code, 0) << daemon.Log();
  const std::string job = json::parse(submitted.out)["job"].get<std::string>();

  constexpr std::size_t kReplyBound = std::size_t{4} << 20;
  std::string text;
  std::int64_t offset = 0;
  int pages = 0;
  while (true) {
    const json body = pages == 0 ? json{{"job", job}} : json{{"job", job}, {"offset", offset}};
    const DaemonProcess::Reply reply = daemon.Call("result", body.dump());
    ASSERT_EQ(reply.status, 0) << reply.error;
    EXPECT_LE(reply.body.dump().size(), kReplyBound);
    const json& page = reply.body.at("page");
    EXPECT_EQ(page["offset"], offset);
    text += page["text"].get<std::string>();
    offset = page["next_offset"].get<std::int64_t>();
    ++pages;
    if (offset == page["bytes"].get<std::int64_t>()) break;
    ASSERT_LT(pages, 100);
  }
  EXPECT_GE(pages, 4);
  EXPECT_EQ(json::parse(text)["result"]["simulation"]["u"].size(), 200'000u);

  // An offset past the end, or inside a character, names the field.
  const DaemonProcess::Reply beyond =
      daemon.Call("result", json{{"job", job}, {"offset", offset + 1}}.dump());
  EXPECT_EQ(beyond.status, 2);
  EXPECT_EQ(beyond.body["error"]["field"], "offset");
  // A small result is still sent whole, in the reply itself.
  const std::string small = WriteSpec(daemon.folder(), "small.json", ReadExample("simulate_alpha_0.9.json"));
  const ProgramRun small_run = RunClient({"submit", small, "--wait", "--json"}, daemon.domain());
  ASSERT_EQ(small_run.exit_code, 0);
  const DaemonProcess::Reply whole = daemon.Call(
      "result", json{{"job", json::parse(small_run.out)["job"]}}.dump());
  EXPECT_EQ(whole.status, 0);
  EXPECT_FALSE(whole.body.contains("page"));
  EXPECT_EQ(whole.body["status"], "done");
}

// A query with results is one reply too: the results that fit come in it, a result that does
// not is named with its size, and `foid query --results` fetches that one by pages, so what it
// prints is the whole of every result.
TEST(DaemonLargeResult, QueryWithResultsKeepsEveryReplyWithinFourMebibytes) {
  DaemonProcess daemon;
  daemon.Start();
  json large = LargeSimulation();
  large["samples"] = 200'000;  // ~14 MB of result
  const std::string large_path = WriteSpec(daemon.folder(), "large.json", large);
  const std::string small_path =
      WriteSpec(daemon.folder(), "small.json", ReadExample("simulate_alpha_0.9.json"));
  std::vector<std::string> jobs;
  for (const std::string& path : {large_path, small_path}) {
    const ProgramRun run = RunClient({"submit", path, "--wait", "--json"}, daemon.domain());
    ASSERT_EQ(run.exit_code, 0) << daemon.Log();
    jobs.push_back(json::parse(run.out)["job"].get<std::string>());
  }

  const DaemonProcess::Reply reply =
      daemon.Call("query", json{{"kind", "simulate"}, {"include_results", true}}.dump());
  ASSERT_EQ(reply.status, 0) << reply.error;
  EXPECT_LE(reply.body.dump().size(), std::size_t{4} << 20);
  ASSERT_EQ(reply.body["jobs"].size(), 2u);  // newest first: the small job, then the large
  const json& small_row = reply.body["jobs"][0];
  const json& large_row = reply.body["jobs"][1];
  EXPECT_EQ(small_row["job"], jobs[1]);
  EXPECT_FALSE(small_row.contains("result_omitted"));
  EXPECT_EQ(small_row["result"]["simulation"]["y"].size(), 500u);
  EXPECT_EQ(large_row["job"], jobs[0]);
  EXPECT_TRUE(large_row["result"].is_null());
  EXPECT_GT(large_row["result_omitted"]["bytes"].get<std::int64_t>(), std::int64_t{4} << 20);

  const ProgramRun queried =
      RunClient({"query", "--kind", "simulate", "--results", "--json"}, daemon.domain());
  ASSERT_EQ(queried.exit_code, 0) << queried.out << daemon.Log();
  const json printed = json::parse(queried.out);
  ASSERT_EQ(printed["jobs"].size(), 2u);
  for (std::size_t row = 0; row < 2; ++row) {
    const json& job = printed["jobs"][row];
    EXPECT_FALSE(job.contains("result_omitted"));
    const ProgramRun fetched = RunClient({"result", job["job"].get<std::string>(), "--json"}, daemon.domain());
    ASSERT_EQ(fetched.exit_code, 0);
    EXPECT_TRUE(job["result"] == json::parse(fetched.out)["result"]) << "row " << row;
  }
  EXPECT_EQ(printed["jobs"][1]["result"]["simulation"]["u"].size(), 200'000u);
}

}  // namespace
}  // namespace foid::testing
