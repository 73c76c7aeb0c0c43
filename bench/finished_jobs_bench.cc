// foid_finished_jobs_bench — does what foidd holds grow with the jobs it has finished?
//
// foidd is sent N small jobs over DDS by one client, submits kept at most `kAhead` ahead of
// the finished ones so that the queue stays short. After every N/10 finished jobs the bench
// prints foidd's resident memory (VmRSS, its peak VmHWM) and the database size. Each job is a
// 20-sample simulation (exact recursion) with its own noise seed: the point is their number.
// With --health the same
// number of `health` calls is sent instead, which separates the request path from the jobs.
//
// By default the bench starts a foidd of its own (tests/server/daemon_harness, two workers,
// fresh database); with --domain D it measures the foidd already serving domain D on this
// machine (its pid and database come from `health`), e.g. one started under a heap profiler.
//
//   build/bench/foid_finished_jobs_bench [--jobs N] [--health] [--domain D] [--json]

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "proto/participant.h"
#include "proto/request_client.h"
#include "proto/uuid.h"
#include "tests/server/daemon_harness.h"

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// How far submits may run ahead of finished jobs: enough to keep both workers busy, few
// enough that the queue itself is not what the memory measures.
constexpr int kAhead = 200;

long StatusKibibytes(long pid, const std::string& key) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(key + ":", 0) == 0) return std::atol(line.c_str() + key.size() + 1);
  throw std::runtime_error("no " + key + " for pid " + std::to_string(pid) +
                           " (is foidd on this machine?)");
}

// The foidd measured: a client of it, its pid and database file.
class Target {
 public:
  explicit Target(std::optional<std::uint32_t> domain) {
    if (!domain) {
      own_.emplace();
      own_->Start();
      domain = own_->domain();
    }
    participant_.emplace(*domain);
    client_.emplace(*participant_, foid::transport::RandomUuid());
    if (!client_->WaitForService(milliseconds(10'000)))
      throw std::runtime_error("no foidd answers on DDS domain " + std::to_string(*domain));
    const json health = Call("health", "{}");
    pid_ = health["daemon"]["pid"].get<long>();
    database_ = health["daemon"]["database"].get<std::string>();
  }

  json Call(const std::string& method, const std::string& body) {
    const auto reply = client_->Call(method, body, milliseconds(60'000), milliseconds(1000));
    if (!reply) throw std::runtime_error("no reply to " + method + " within 60 s");
    if (reply->status != foid::transport::ReplyStatus::kOk)
      throw std::runtime_error(method + " failed: " + reply->error + " " + reply->body);
    return json::parse(reply->body);
  }

  int Finished() {
    const json jobs = Call("health", "{}")["jobs"];
    return jobs["done"].get<int>() + jobs["failed"].get<int>() + jobs["cancelled"].get<int>();
  }

  json Sample(int count, Clock::time_point start) const {
    std::error_code no_file;
    const auto database = std::filesystem::file_size(database_, no_file);
    return {{"count", count},
            {"seconds", std::chrono::duration<double>(Clock::now() - start).count()},
            {"rss_kib", StatusKibibytes(pid_, "VmRSS")},
            {"peak_rss_kib", StatusKibibytes(pid_, "VmHWM")},
            {"database_bytes", no_file ? 0 : database}};
  }

  void StopOwn() {
    client_.reset();
    participant_.reset();
    if (own_) own_->Stop();
  }

 private:
  std::optional<foid::testing::DaemonProcess> own_;  // first: stopped after the client goes
  std::optional<foid::transport::Participant> participant_;
  std::optional<foid::transport::RequestClient> client_;
  long pid_ = -1;
  std::string database_;
};

void PrintHeader(std::ostream& out, const std::string& counted) {
  out << std::setw(9) << counted << std::setw(12) << "time" << std::setw(13) << "RSS"
      << std::setw(13) << "peak RSS" << std::setw(14) << "database" << "\n";
}

void PrintRow(const json& sample, std::ostream& out) {
  out << std::setw(9) << sample["count"].get<int>() << std::fixed << std::setprecision(1)
      << std::setw(10) << sample["seconds"].get<double>() << " s" << std::setw(9)
      << sample["rss_kib"].get<long>() / 1024.0 << " MiB" << std::setw(9)
      << sample["peak_rss_kib"].get<long>() / 1024.0 << " MiB" << std::setw(10)
      << sample["database_bytes"].get<double>() / (1 << 20) << " MiB" << std::endl;
}

// Submits `jobs` small jobs, `kAhead` at most unfinished; calls `sample` after each tenth.
template <typename OnStep>
void RunJobs(Target& target, int jobs, OnStep sample) {
  json spec = foid::testing::ReadExample("simulate_alpha_0.9.json");
  spec["samples"] = 20;
  spec["simulation"] = {{"method", "exact"}};
  const int step = jobs / 10;
  const int finished_before = target.Finished();  // an external foidd may have history
  int submitted = 0, finished = 0;
  while (finished < jobs) {
    while (submitted < jobs && submitted - finished < kAhead) {
      spec["noise_seed"] = submitted + 1;
      target.Call("submit", spec.dump());
      ++submitted;
    }
    const int before = finished;
    finished = target.Finished() - finished_before;
    if (finished / step != before / step || finished >= jobs) sample(finished);
    if (submitted - finished >= kAhead) std::this_thread::sleep_for(milliseconds(20));
  }
}

template <typename OnStep>
void RunHealthCalls(Target& target, int calls, OnStep sample) {
  const int step = calls / 10;
  for (int call = 1; call <= calls; ++call) {
    target.Call("health", "{}");
    if (call % step == 0) sample(call);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"foidd's memory as it finishes many small jobs (or answers many calls)"};
  int count = 100'000;
  bool health_only = false, as_json = false;
  std::optional<std::uint32_t> domain;
  app.add_option("--jobs", count, "jobs (or health calls) to send")->check(CLI::Range(10, 10'000'000));
  app.add_flag("--health", health_only, "send health calls instead of jobs");
  app.add_option("--domain", domain, "measure the foidd already serving this DDS domain");
  app.add_flag("--json", as_json, "print one JSON document");
  CLI11_PARSE(app, argc, argv);
  try {
    Target target(domain);
    const auto start = Clock::now();
    const std::string counted = health_only ? "calls" : "finished";
    json samples = json::array({target.Sample(0, start)});
    if (!as_json) {
      std::cout << "foidd, " << count << (health_only ? " health calls" : " jobs of 20 samples")
                << "\n";
      PrintHeader(std::cout, counted);
      PrintRow(samples.back(), std::cout);
    }
    const auto sample = [&](int done) {
      samples.push_back(target.Sample(done, start));
      if (!as_json) PrintRow(samples.back(), std::cout);
    };
    if (health_only) RunHealthCalls(target, count, sample);
    else RunJobs(target, count, sample);
    target.StopOwn();
    if (as_json)
      std::cout << json{{"count", count}, {"counted", counted}, {"samples", samples}}.dump(2) << "\n";
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "foid_finished_jobs_bench: " << error.what() << "\n";
    return 1;
  }
}
