// foid_admission_bench — does admitting the largest job foidd accepts hold up other requests?
//
// A real foidd (tests/server/daemon_harness, two workers) is sent, over DDS, the largest
// submits its admission bounds allow, while a second client sends `health` back to back:
//   a. an experiment of runs × power bounds = 10^5 (the bound): 4002 unit rows at 25 runs
//      per unit;
//   b. an identify job whose inline data fills the 16 MiB body bound (8.3·10^5 samples);
//   c. a 600 kB body of nested brackets (refused at depth 65).
// With --campaign, instead: a campaign_add whose campaign's record reaches ≈ 16 MiB (a rig
// campaign of 2 rounds of 360 000 samples, round 1 played and added through `foid campaign`
// first, then round 2's data, an 8 MB body, sent): foidd parses the last step's stored 8 MB
// spec and its result (round 2's signal), and admits and commits the 16.6 MB spec of the next
// step.
// `health` is asked by another process (this program re-run as `--health-loop DOMAIN FILE`,
// with a participant of its own, as a user's `foid health` would be), every 10 ms. For each
// submit it prints the submit's round trip and the health round trips that overlapped it
// (count, median, p99, max), beside health alone before any submit, and the UDP datagrams the
// kernel dropped for a full receive buffer meanwhile (/proc/net/snmp RcvbufErrors, counted for
// the whole machine). The goal (docs/limits-and-faults.md "Hostile input"): no health waits
// longer than 100 ms.
//
//   build/bench/foid_admission_bench [--campaign] [--foidd PATH] [--json]
//
// --foidd runs that foidd instead of this build's (another build's, to compare before and after
// a change; its schema must be this build's).

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "proto/participant.h"
#include "proto/request_client.h"
#include "tests/server/daemon_harness.h"
#include "tests/server/rig_csv.h"
#include "tests/support/wait_until.h"

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

double Milliseconds(Clock::duration duration) {
  return std::chrono::duration<double, std::milli>(duration).count();
}

using Call = std::pair<Clock::time_point, Clock::time_point>;

json Summary(const std::vector<double>& samples) {
  if (samples.empty()) return {{"count", 0}};
  std::vector<double> sorted = samples;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&sorted](double quantile) {
    return sorted[static_cast<std::size_t>(quantile * static_cast<double>(sorted.size() - 1))];
  };
  return {{"count", sorted.size()},
          {"median_ms", at(0.5)},
          {"p99_ms", at(0.99)},
          {"max_ms", sorted.back()}};
}

// The health round trips that were in flight during [start, end).
std::vector<double> Overlapping(const std::vector<Call>& calls, Clock::time_point start,
                                Clock::time_point end) {
  std::vector<double> overlapping;
  for (const auto& [call_start, call_end] : calls)
    if (call_end > start && call_start < end)
      overlapping.push_back(Milliseconds(call_end - call_start));
  return overlapping;
}

// UDP datagrams dropped for a full socket receive buffer, machine-wide.
long long UdpReceiveBufferDrops() {
  std::ifstream snmp("/proc/net/snmp");
  std::string header, values;
  while (std::getline(snmp, header) && std::getline(snmp, values)) {
    if (header.rfind("Udp:", 0) != 0) continue;
    std::istringstream names(header), numbers(values);
    std::string name, number;
    while (names >> name && numbers >> number)
      if (name == "RcvbufErrors") return std::stoll(number);
  }
  return -1;
}

// --health-loop: asks health every 10 ms until stdin closes, and writes each round trip's
// start and end (steady clock, ns: the same clock in every process) to `path`.
int HealthLoop(std::uint32_t domain, const std::string& path) {
  foid::transport::Participant participant(domain);
  foid::transport::RequestClient client(participant, "bench-health");
  if (!client.WaitForService(milliseconds(10'000))) return 1;
  std::ofstream out(path);
  std::cout << "ready" << std::endl;
  Clock::time_point next = Clock::now();
  for (;;) {
    pollfd input{STDIN_FILENO, POLLIN, 0};
    if (poll(&input, 1, 0) > 0) return 0;  // EOF (or anything) on stdin: stop
    const Clock::time_point start = Clock::now();
    if (!client.Call("health", "{}", milliseconds(30'000), milliseconds(1000))) return 1;
    out << start.time_since_epoch().count() << " " << Clock::now().time_since_epoch().count()
        << "\n";
    next += milliseconds(10);
    std::this_thread::sleep_until(std::max(next, Clock::now()));
  }
}

std::vector<Call> ReadCalls(const std::string& path) {
  std::ifstream in(path);
  std::vector<Call> calls;
  Clock::rep start = 0, end = 0;
  while (in >> start >> end)
    calls.emplace_back(Clock::time_point(Clock::duration(start)),
                       Clock::time_point(Clock::duration(end)));
  return calls;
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

// The rig campaign of --campaign: two rounds whose record, after round 2, makes a spec just
// under the 16 MiB bound (≈ 23 bytes a sample for u and y at 7 digits).
constexpr int kRigSamplesPerRound = 360'000;
constexpr double kRigSamplingTime = 0.05;  // examples/campaign_rig.json's

// A rig's 7 significant digits: what the record holds, and its size.
double RigDigits(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.7g", value);
  return std::strtod(text, nullptr);
}

// What the rig plays (u) and measures (y, through a first-order lag): the data of one round.
std::pair<std::vector<double>, std::vector<double>> RigRound(const std::vector<double>& signal) {
  std::vector<double> u, y;
  double output = 0.0;
  for (const double input : signal) {
    u.push_back(RigDigits(input));
    output = 0.95 * output + 0.05 * u.back();
    y.push_back(RigDigits(output));
  }
  return {u, y};
}

struct CampaignAddCase {
  std::string body;                    // round 2's campaign_add
  std::size_t record_spec_bytes = 0;   // the spec it makes: the step job foidd stores
};

// Starts the rig campaign and adds round 1 through the real `foid campaign` (which waits for
// each step's job), and returns round 2's campaign_add: the one to measure.
CampaignAddCase PrepareCampaignAdd(const foid::testing::DaemonProcess& daemon) {
  json spec = foid::testing::ReadExample("campaign_rig.json");
  spec["campaign"]["rounds"] = 2;
  spec["campaign"]["samples_per_round"] = kRigSamplesPerRound;
  const std::filesystem::path folder = daemon.folder();
  const std::string spec_path = foid::testing::WriteSpec(folder, "rig_campaign.json", spec);
  const std::string round_1 = (folder / "round-1.csv").string();
  const foid::testing::ProgramRun started = foid::testing::RunClient(
      {"--timeout", "120", "campaign", "start", spec_path, "--out", round_1, "--json"},
      daemon.domain());
  if (started.exit_code != 0) throw std::runtime_error("campaign start: " + started.out);
  const std::string campaign = json::parse(started.out)["campaign"].get<std::string>();
  const auto [u_1, y_1] = RigRound(foid::testing::ReadSignalCsv(round_1));
  const std::string data_1 = (folder / "data-1.csv").string();
  foid::testing::WriteRigDataCsv(data_1, u_1, y_1, kRigSamplingTime, /*significant_digits=*/7);
  const std::string round_2 = (folder / "round-2.csv").string();
  const foid::testing::ProgramRun added = foid::testing::RunClient(
      {"--timeout", "120", "campaign", "add", campaign, data_1, "--out", round_2, "--json"},
      daemon.domain());
  if (added.exit_code != 0) throw std::runtime_error("campaign add: " + added.out);
  const auto [u_2, y_2] = RigRound(foid::testing::ReadSignalCsv(round_2));
  CampaignAddCase add;
  add.body = json{{"campaign", campaign}, {"data", {{"u", u_2}, {"y", y_2}}}}.dump();
  std::vector<double> u = u_1, y = y_1;
  u.insert(u.end(), u_2.begin(), u_2.end());
  y.insert(y.end(), y_2.begin(), y_2.end());
  spec["data"] = {{"u", u}, {"y", y}};
  add.record_spec_bytes = spec.dump().size();
  return add;
}

struct Options {
  bool as_json = false;
  bool campaign = false;
  std::string foidd;  // empty: this build's
};

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--health-loop")
    return HealthLoop(static_cast<std::uint32_t>(std::stoul(argv[2])), argv[3]);
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--json") {
      options.as_json = true;
    } else if (argument == "--campaign") {
      options.campaign = true;
    } else if (argument == "--foidd" && i + 1 < argc) {
      options.foidd = argv[++i];
    } else {
      std::cerr << "usage: foid_admission_bench [--campaign] [--foidd PATH] [--json]\n";
      return 2;
    }
  }
  foid::testing::DaemonProcess daemon;
  foid::transport::Participant participant(daemon.domain());
  foid::transport::RequestClient submitter(participant, "bench-submitter");
  if (!options.foidd.empty()) {
    daemon.UseLauncher(
        [&options](std::vector<std::string> arguments) {
          arguments.front() = options.foidd;
          return arguments;
        },
        [&submitter] {
          const auto reply = submitter.Call("health", "{}", milliseconds(2000), milliseconds(1000));
          return reply && reply->status == foid::transport::ReplyStatus::kOk;
        });
  }
  daemon.Start();
  if (!submitter.WaitForService(milliseconds(10'000))) {
    std::cerr << "foid_admission_bench: foidd was not found\n";
    return 1;
  }
  std::optional<CampaignAddCase> campaign_add;
  if (options.campaign) {
    std::cerr << "foid_admission_bench: a rig campaign of 2 rounds of " << kRigSamplesPerRound
              << " samples, round 1 added\n";
    try {
      campaign_add = PrepareCampaignAdd(daemon);
    } catch (const std::exception& error) {
      std::cerr << "foid_admission_bench: " << error.what() << "\n";
      return 1;
    }
  }
  const std::string calls_path = (daemon.folder() / "health_calls.txt").string();
  const std::string command = std::filesystem::read_symlink("/proc/self/exe").string() +
                              " --health-loop " + std::to_string(daemon.domain()) +
                              " " + calls_path;
  // The loop's stdin is our pipe (closing it stops the loop); its "ready" comes on its stdout,
  // which the shell sends to a file that this process then waits on.
  const std::string ready_path = (daemon.folder() / "health_ready.txt").string();
  FILE* health_loop = popen((command + " > " + ready_path).c_str(), "w");
  if (!health_loop) return 1;
  const bool ready = foid::test_support::WaitUntil(Clock::now() + std::chrono::seconds(30), [&] {
    std::ifstream file(ready_path);
    std::string word;
    return file >> word && word == "ready";
  });
  if (!ready) {
    std::cerr << "foid_admission_bench: the health loop did not find foidd\n";
    pclose(health_loop);
    return 1;
  }
  const Clock::time_point alone_start = Clock::now();
  std::this_thread::sleep_for(milliseconds(1000));  // health alone
  const Clock::time_point alone_end = Clock::now();
  struct Case {
    std::string name, method, body;
    Clock::time_point start, end;
    int status = -1;
    long long udp_drops = 0;
  };
  std::vector<Case> cases;
  if (campaign_add) {
    cases = {{"campaign_add_16MiB_record", "campaign_add", campaign_add->body, {}, {}}};
  } else {
    cases = {{"experiment_1e5_runs", "submit", LargestExperiment(), {}, {}},
             {"identify_16MiB_body", "submit", LargestIdentify(), {}, {}},
             {"nested_600kB_body", "submit",
              std::string(300'000, '[') + std::string(300'000, ']'), {}, {}}};
  }
  for (Case& submit : cases) {
    std::cerr << "foid_admission_bench: " << submit.name << " (" << submit.body.size()
              << " bytes)\n";
    const long long drops_before = UdpReceiveBufferDrops();
    submit.start = Clock::now();
    const auto reply =
        submitter.Call(submit.method, submit.body, milliseconds(120'000), milliseconds(1000));
    submit.end = Clock::now();
    submit.udp_drops = UdpReceiveBufferDrops() - drops_before;
    submit.status = reply ? static_cast<int>(reply->status) : -1;
    std::this_thread::sleep_for(milliseconds(500));  // health calls resume between cases
  }
  pclose(health_loop);
  daemon.Stop();
  const std::vector<Call> calls = ReadCalls(calls_path);
  json report = {{"health_alone", Summary(Overlapping(calls, alone_start, alone_end))}};
  if (!options.foidd.empty()) report["foidd"] = options.foidd;
  if (campaign_add) report["campaign_record_spec_bytes"] = campaign_add->record_spec_bytes;
  for (const Case& submit : cases)
    report[submit.name] = {{"body_bytes", submit.body.size()},
                           {"submit_ms", Milliseconds(submit.end - submit.start)},
                           {"submit_status", submit.status},
                           {"udp_receive_buffer_drops", submit.udp_drops},
                           {"health_during_submit",
                            Summary(Overlapping(calls, submit.start, submit.end))}};
  if (options.as_json) {
    std::cout << report.dump(2) << "\n";
    return 0;
  }
  std::cout << std::fixed << std::setprecision(1);
  const auto print_health = [](const json& health) {
    std::cout << health["count"] << " calls";
    if (health["count"] > 0)
      std::cout << ", median " << health["median_ms"].get<double>() << " ms, p99 "
                << health["p99_ms"].get<double>() << " ms, max "
                << health["max_ms"].get<double>() << " ms";
  };
  if (campaign_add)
    std::cout << "the campaign's record after the add: a spec of "
              << campaign_add->record_spec_bytes << " bytes\n";
  std::cout << "health alone: ";
  print_health(report["health_alone"]);
  std::cout << "\n";
  for (const Case& submit : cases) {
    const json& row = report[submit.name];
    std::cout << submit.name << ": " << row["body_bytes"] << " bytes, submit "
              << row["submit_ms"].get<double>() << " ms (status " << row["submit_status"]
              << ", " << row["udp_receive_buffer_drops"] << " UDP drops); health during it: ";
    print_health(row["health_during_submit"]);
    std::cout << "\n";
  }
  return 0;
}
