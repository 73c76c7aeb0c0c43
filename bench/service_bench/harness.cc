#include "bench/service_bench/harness.h"

#include <sys/vfs.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

namespace foid::bench {

namespace {
volatile std::sig_atomic_t stop_requested = 0;
}  // namespace

void RequestStop(int) { stop_requested = 1; }
void ThrowIfStopRequested() {
  if (stop_requested) throw std::runtime_error("interrupted by a signal");
}

std::string SecondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", seconds);
  return text;
}

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double Microseconds(Clock::duration duration) {
  return std::chrono::duration<double, std::micro>(duration).count();
}

json LoadAverage() {
  std::ifstream file("/proc/loadavg");
  double one = 0, five = 0, fifteen = 0;
  file >> one >> five >> fifteen;
  return {{"1min", one}, {"5min", five}, {"15min", fifteen}};
}

json ReadExample(const std::string& name) {
  const std::string path = std::string(FOID_EXAMPLES) + "/" + name;
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read " + path);
  return json::parse(file);
}

std::string ReadTail(const std::filesystem::path& path, std::size_t bytes) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  const std::string all = text.str();
  if (all.empty()) return "(empty)\n";
  return all.size() <= bytes ? all : "…" + all.substr(all.size() - bytes);
}

// Nearest-rank percentiles and the maximum of a sample, in µs.
json Percentiles(std::vector<double> microseconds) {
  std::sort(microseconds.begin(), microseconds.end());
  const auto rank = [&](double p) {
    const std::size_t index = static_cast<std::size_t>(std::ceil(p * microseconds.size()));
    return microseconds[std::clamp<std::size_t>(index, 1, microseconds.size()) - 1];
  };
  return {{"count", microseconds.size()}, {"p50_us", rank(0.50)}, {"p90_us", rank(0.90)},
          {"p99_us", rank(0.99)},         {"max_us", microseconds.back()}};
}

json DesignSpec(int index) {
  json spec = ReadExample("design_alpha_1.0.json");
  spec["design"]["application"]["mode"] = "check";
  spec["design"]["power_bound"] = 1.0 + 0.5 * index;
  return spec;
}

std::string SubmitOne(FoiddSession& daemon, const json& spec) {
  const json reply = daemon.Call("submit", spec);
  if (reply["duplicate"].get<bool>())
    throw std::runtime_error("submit reported a duplicate: " + reply.dump());
  return reply["job"].get<std::string>();
}

json RunInProcess(const BenchOptions& options, const json& spec, int copies) {
  const TemporaryFolder folder(options.temporary_root);
  const std::filesystem::path spec_path = folder.path() / "spec.json";
  std::ofstream(spec_path) << spec.dump(2);
  const auto output = [&](int copy) { return folder.path() / ("result" + std::to_string(copy)); };
  const auto start = Clock::now();
  std::vector<std::unique_ptr<ChildProcess>> runs;
  for (int copy = 0; copy < copies; ++copy)
    runs.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{FOID_CLI, "run", spec_path.string(), "--json"}, output(copy)));
  const auto timeout = std::chrono::duration<double>(options.job_timeout_s);
  for (const auto& run : runs)
    if (!run->WaitForEnd(timeout - (Clock::now() - start)))
      throw std::runtime_error("foid run did not finish within " +
                               SecondsText(options.job_timeout_s));
  const double wall_s = SecondsSince(start);
  double cpu_s = 0;
  json first;
  for (int copy = 0; copy < copies; ++copy) {
    if (*runs[copy]->Ended() != "exit code 0")
      throw std::runtime_error("foid run ended with " + *runs[copy]->Ended() + ": " +
                               ReadTail(output(copy), 2000));
    std::ifstream file(output(copy));
    const json result = json::parse(file);
    if (result["status"] != "done") throw std::runtime_error("foid run: " + result["status"].dump());
    if (copy == 0) first = result;
    cpu_s += runs[copy]->cpu_seconds();
  }
  return {{"copies", copies},
          {"wall_s", wall_s},
          {"job_s", first.at("timing").at("seconds")},
          {"cpu_s", cpu_s},
          {"load_average", LoadAverage()}};
}

// Known magic numbers of statfs(2); the rest by number.
std::string FileSystemType(const std::string& path) {
  struct statfs info {};
  if (statfs(path.c_str(), &info) != 0) return "unknown";
  switch (static_cast<unsigned long>(info.f_type)) {
    case 0x01021994: return "tmpfs (fsync costs nothing)";
    case 0xEF53: return "ext2/3/4";
    case 0x58465342: return "xfs";
    case 0x9123683E: return "btrfs";
    case 0x794C7630: return "overlayfs";
    default: {
      char text[32];
      std::snprintf(text, sizeof text, "type 0x%lx", static_cast<unsigned long>(info.f_type));
      return text;
    }
  }
}

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}


}  // namespace foid::bench
