// b. Throughput of small design jobs: K submitted back to back, then waited for, on 1 and on
// 2 workers; and `foid run` of one design, the same job without the service.
#include <algorithm>
#include <string>
#include <vector>

#include "bench/service_bench/measurements.h"

namespace foid::bench {
namespace {

// The median of `foid run` of one design spec over a few runs: what a design job costs
// without the service.
json MeasureDesignInProcess(const BenchOptions& options) {
  constexpr int kRuns = 5;
  std::cerr << "design jobs: " << kRuns << " × foid run (in-process)\n";
  std::vector<double> wall_s, job_s;
  for (int run = 0; run < kRuns; ++run) {
    const json timing = RunInProcess(options, DesignSpec(run));
    wall_s.push_back(timing["wall_s"].get<double>());
    job_s.push_back(timing["job_s"].get<double>());
  }
  std::sort(wall_s.begin(), wall_s.end());
  std::sort(job_s.begin(), job_s.end());
  return {{"runs", kRuns}, {"median_wall_s", wall_s[kRuns / 2]}, {"median_job_s", job_s[kRuns / 2]}};
}

json MeasureDesignThroughput(const BenchOptions& options, int workers) {
  std::cerr << "design jobs: " << options.design_jobs << " on foidd --workers " << workers << "\n";
  FoiddSession daemon(options, workers);
  std::vector<json> specs;
  for (int index = 0; index < options.design_jobs; ++index) specs.push_back(DesignSpec(index));
  std::vector<double> submit_microseconds;
  std::vector<std::string> jobs;
  const auto start = Clock::now();
  for (const json& spec : specs) {
    const auto submit_start = Clock::now();
    jobs.push_back(SubmitOne(daemon, spec));
    submit_microseconds.push_back(Microseconds(Clock::now() - submit_start));
  }
  const double submitted_s = SecondsSince(start);
  const json health = daemon.WaitForTerminalJobs(options.design_jobs, options.job_timeout_s,
                                                 milliseconds(20));
  const double wall_s = SecondsSince(start);
  const json load = LoadAverage();

  // After the clock: every job's own result, to check it and to see where the time went.
  double job_seconds = 0, solver_seconds = 0;
  int done = 0;
  std::size_t result_bytes = 0;
  for (const std::string& job : jobs) {
    const auto reply = daemon.CallText("result", json{{"job", job}}.dump());
    const json result = json::parse(reply.body);
    result_bytes += reply.body.size();
    if (result.value("status", "") != "done") continue;
    ++done;
    job_seconds += result.at("timing").at("seconds").get<double>();
    solver_seconds += result.at("result").at("solver").at("seconds").get<double>();
  }
  const double cpu_s = daemon.StopForCpuSeconds();
  return {{"workers", workers},
          {"jobs", options.design_jobs},
          {"done", done},
          {"failed", health["jobs"]["failed"]},
          {"cancelled", health["jobs"]["cancelled"]},
          {"submit", Percentiles(submit_microseconds)},
          {"submit_request_bytes", specs.front().dump().size()},
          {"submit_all_s", submitted_s},
          {"wall_s", wall_s},
          {"jobs_per_s", options.design_jobs / wall_s},
          {"mean_job_s", done ? job_seconds / done : 0.0},
          {"mean_solver_s", done ? solver_seconds / done : 0.0},
          {"mean_result_bytes", result_bytes / jobs.size()},
          {"session_cpu_s", cpu_s},
          {"foidd_start_s", daemon.start_seconds()},
          {"load_average", load}};
}

}  // namespace

json MeasureDesignJobs(const BenchOptions& options) {
  json designs = json::array();
  for (int workers : {1, 2}) designs.push_back(MeasureDesignThroughput(options, workers));
  const double design_speed_up =
      designs[1]["jobs_per_s"].get<double>() / designs[0]["jobs_per_s"].get<double>();
  return {{"runs", designs}, {"speed_up", design_speed_up}, {"foid_run", MeasureDesignInProcess(options)}};
}

}  // namespace foid::bench
