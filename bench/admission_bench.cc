// foid_admission_bench — does admitting the largest job foidd accepts hold up other requests?
//
// A real foidd (tests/server/daemon_harness, two workers) is sent, over DDS, the largest
// submits its admission bounds allow, while a second client sends `health` back to back:
//   a. an experiment of runs × power bounds = 10^5 (the bound): 4002 unit rows at 25 runs
//      per unit;
//   b. an identify job whose inline data fills the 16 MiB body bound (8.3·10^5 samples);
//   c. a 600 kB body of nested brackets (refused at depth 65).
// For each it prints the submit's round trip and the health round trips that overlapped it
// (count, median, max), beside health alone before any submit. "Promptly" means: no health
// waits longer than the submit's own admission, and none a whole client resend (1 s).
//
//   build/bench/foid_admission_bench [--json]

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "proto/participant.h"
#include "proto/request_client.h"
#include "tests/server/daemon_harness.h"

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

double Milliseconds(Clock::duration duration) {
  return std::chrono::duration<double, std::milli>(duration).count();
}

struct Overlap {
  double submit_ms = 0;
  int submit_status = -1;
  std::vector<double> health_ms;  // health calls that were in flight while the submit was
};

json Summary(const std::vector<double>& samples) {
  if (samples.empty()) return {{"count", 0}};
  std::vector<double> sorted = samples;
  std::sort(sorted.begin(), sorted.end());
  return {{"count", sorted.size()},
          {"median_ms", sorted[sorted.size() / 2]},
          {"max_ms", sorted.back()}};
}

// Sends `body` as a submit while `health_client` calls health without pause.
Overlap SubmitWhileHealthRuns(foid::transport::RequestClient& submitter,
                              foid::transport::RequestClient& health_client,
                              const std::string& body) {
  std::atomic<bool> submitting{true};
  std::atomic<Clock::rep> submit_start{0}, submit_end{0};
  std::vector<std::pair<Clock::time_point, Clock::time_point>> calls;
  std::thread health([&] {
    while (submitting.load() || Clock::now().time_since_epoch().count() < submit_end.load()) {
      const Clock::time_point start = Clock::now();
      const auto reply =
          health_client.Call("health", "{}", milliseconds(30'000), milliseconds(1000));
      if (!reply) throw std::runtime_error("health went unanswered for 30 s");
      calls.emplace_back(start, Clock::now());
    }
  });
  std::this_thread::sleep_for(milliseconds(200));  // health calls are already flowing
  const Clock::time_point start = Clock::now();
  submit_start = start.time_since_epoch().count();
  const auto reply = submitter.Call("submit", body, milliseconds(120'000), milliseconds(1000));
  const Clock::time_point end = Clock::now();
  submit_end = (end + milliseconds(200)).time_since_epoch().count();
  submitting = false;
  health.join();
  Overlap overlap;
  overlap.submit_ms = Milliseconds(end - start);
  overlap.submit_status = reply ? static_cast<int>(reply->status) : -1;
  for (const auto& [call_start, call_end] : calls)
    if (call_end > start && call_start < end)
      overlap.health_ms.push_back(Milliseconds(call_end - call_start));
  return overlap;
}

std::string LargestExperiment() {
  json spec = foid::testing::ReadExample("paper_experiment_alpha_0.9.json");
  spec["experiment"]["runs"] = 33'333;  // × 3 power bounds = 99 999 ≤ 10^5
  return spec.dump();
}

std::string LargestIdentify() {
  json spec = foid::testing::ReadExample("identify_alpha_0.9.json");
  spec.erase("data");
  std::string head = spec.dump();
  head.pop_back();
  std::string u, y;
  // "0.1234567," is 10 bytes: 2 × 10 × 830 000 = 16.6 MB, just under 16 MiB with the head.
  for (int i = 0; i < 830'000; ++i) {
    u += (i ? "," : "") + std::string("0.1234567");
    y += (i ? "," : "") + std::string("0.7654321");
  }
  return head + R"(,"data":{"u":[)" + u + R"(],"y":[)" + y + "]}}";
}

}  // namespace

int main(int argc, char** argv) {
  const bool as_json = argc > 1 && std::string(argv[1]) == "--json";
  foid::testing::DaemonProcess daemon;
  daemon.Start();
  foid::transport::Participant participant(daemon.domain());
  foid::transport::RequestClient submitter(participant, "bench-submitter");
  foid::transport::RequestClient health_client(participant, "bench-health");
  if (!submitter.WaitForService(milliseconds(10'000)) ||
      !health_client.WaitForService(milliseconds(10'000))) {
    std::cerr << "foid_admission_bench: foidd was not found\n";
    return 1;
  }
  std::vector<double> alone;
  for (int i = 0; i < 50; ++i) {
    const Clock::time_point start = Clock::now();
    if (!health_client.Call("health", "{}", milliseconds(10'000))) return 1;
    alone.push_back(Milliseconds(Clock::now() - start));
  }
  json report = {{"health_alone", Summary(alone)}};
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"experiment_1e5_runs", LargestExperiment()},
      {"identify_16MiB_body", LargestIdentify()},
      {"nested_600kB_body", std::string(300'000, '[') + std::string(300'000, ']')}};
  for (const auto& [name, body] : cases) {
    std::cerr << "foid_admission_bench: " << name << " (" << body.size() << " bytes)\n";
    const Overlap overlap = SubmitWhileHealthRuns(submitter, health_client, body);
    report[name] = {{"body_bytes", body.size()},
                    {"submit_ms", overlap.submit_ms},
                    {"submit_status", overlap.submit_status},
                    {"health_during_submit", Summary(overlap.health_ms)}};
  }
  daemon.Stop();
  if (as_json) {
    std::cout << report.dump(2) << "\n";
    return 0;
  }
  std::cout << std::fixed << std::setprecision(1) << "health alone: median "
            << report["health_alone"]["median_ms"].get<double>() << " ms, max "
            << report["health_alone"]["max_ms"].get<double>() << " ms\n";
  for (const auto& [name, body] : cases) {
    const json& row = report[name];
    const json& health = row["health_during_submit"];
    std::cout << name << ": " << row["body_bytes"] << " bytes, submit "
              << row["submit_ms"].get<double>() << " ms (status " << row["submit_status"] << "); health during it: "
              << health["count"] << " calls";
    if (health["count"] > 0)
      std::cout << ", median " << health["median_ms"].get<double>() << " ms, max "
                << health["max_ms"].get<double>() << " ms";
    std::cout << "\n";
  }
  return 0;
}
