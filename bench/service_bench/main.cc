// foid_service_bench — what the foidd service costs on this machine, measured from outside:
//   a. round trips of `health` and `status` (sequential, one client), and the whole commands
//      `foid health` and `foid wait JOB` (a finished job) as a user runs them;
//   b. throughput of small design jobs on 1 and on 2 workers;
//   c. one 100-run Monte-Carlo experiment on 1 and on 2 workers, next to `foid run` of the same
//      spec in one process.
// Every measurement starts a foidd child of its own on a fresh SQLite file in a temporary
// folder and a DDS domain of this process's own (loopback only, tests/cyclonedds-loopback.xml);
// the child is stopped and reaped and the folder removed on every way out, errors included.
//
// A plain main rather than Google Benchmark: the things measured are multi-process wall-clock
// times of a few long runs, not a loop that a benchmark harness could repeat and time.
// The table goes to stdout, progress to stderr; --json prints one JSON document instead.

#include <cstdlib>
#include <iomanip>
#include <iostream>

#include <CLI/CLI.hpp>

#include "bench/service_bench/measurements.h"

namespace {

using foid::bench::BenchOptions;
using foid::bench::Format;
using foid::bench::json;

void PrintTable(const json& report, std::ostream& out) {
  const json& load = report["load_average_start"];
  out << "foid service bench: foidd children on loopback DDS domain " << report["domain"]
      << ", databases on " << report["temporary_root"].get<std::string>() << " ("
      << report["temporary_file_system"].get<std::string>() << ")\n"
      << "load average at start " << load["1min"] << " " << load["5min"] << " " << load["15min"]
      << " (1/5/15 min), " << report["cores"] << " cores\n\n";

  const json& trips = report["round_trips"];
  out << "request-reply round trips (" << trips["health"]["count"]
      << " sequential calls after " << report["options"]["warm_up_calls"] << " warm-up calls)\n"
      << "  method        p50         p90         p99         max   request     reply\n";
  for (const char* method : {"health", "status"}) {
    const json& stats = trips[method];
    out << "  " << std::left << std::setw(8) << method << std::right;
    for (const char* key : {"p50_us", "p90_us", "p99_us", "max_us"})
      out << Format("%9.0f µs", stats[key].get<double>());
    out << Format("%8.0f B", stats["request_bytes"].get<double>())
        << Format("%8.0f B", stats["reply_bytes"].get<double>()) << "\n";
  }
  for (const char* name : {"health", "wait"}) {
    const json& command = trips[std::string("foid_") + name + "_command"];
    out << "  the whole command `foid " << name << (std::string(name) == "wait" ? " JOB" : "")
        << " --json` (" << command["count"] << " runs): wall p50"
        << Format(" %.1f ms,", 1e-3 * command["p50_us"].get<double>())
        << Format(" p90 %.1f ms,", 1e-3 * command["p90_us"].get<double>())
        << Format(" max %.1f ms;", 1e-3 * command["max_us"].get<double>())
        << Format(" CPU %.1f ms a command\n", 1e-3 * command["mean_cpu_us"].get<double>());
  }

  const json& designs = report["design_throughput"];
  out << "\ndesign jobs (examples/design_alpha_1.0.json, power_bound 1, 1.5, 2, …; mode check)\n"
      << "  workers  jobs  failed   submit p50   submit p99  all submitted       wall"
         "      throughput  mean job  mean solver    CPU used\n";
  for (const json& row : designs["runs"]) {
    out << Format("  %7.0f", row["workers"].get<double>())
        << Format("%6.0f", row["jobs"].get<double>())
        << Format("%8.0f", row["failed"].get<double>())
        << Format("%10.0f µs", row["submit"]["p50_us"].get<double>())
        << Format("%10.0f µs", row["submit"]["p99_us"].get<double>())
        << Format("%13.2f s", row["submit_all_s"].get<double>())
        << Format("%9.2f s", row["wall_s"].get<double>())
        << Format("%9.1f jobs/s", row["jobs_per_s"].get<double>())
        << Format("%7.1f ms", 1e3 * row["mean_job_s"].get<double>())
        << Format("%10.1f ms", 1e3 * row["mean_solver_s"].get<double>())
        << Format("%8.2f s", row["session_cpu_s"].get<double>())
        << Format(" = %.2f cores\n", row["session_cpu_s"].get<double>() / row["wall_s"].get<double>());
  }
  const json& alone = designs["foid_run"];
  out << Format("  speed-up 2 vs 1 worker: %.2f ×;", designs["speed_up"].get<double>())
      << Format(" foid run of one design: %.1f ms in RunJob", 1e3 * alone["median_job_s"].get<double>())
      << Format(", %.0f ms process wall (median of 5)\n", 1e3 * alone["median_wall_s"].get<double>())
      << "  (mean job: the daemon's started-to-finished time; CPU used: foidd and its workers over"
         " the whole session, and that over the wall time)\n";

  if (!report.contains("experiment")) return;
  const json& experiment = report["experiment"];
  out << "\nexperiment (examples/paper_experiment_alpha_0.9.json: CVODE, 3 power bounds × 100 "
         "runs, "
      << experiment["runs"][0]["units"] << " units)\n";
  for (const json& row : experiment["runs"]) {
    out << Format("  foidd, %.0f worker(s)      ", row["workers"].get<double>())
        << Format("%8.2f s submit to done", row["wall_s"].get<double>())
        << Format(" (%.2f s running),", row["job_s"].get<double>())
        << Format(" %.2f s CPU", row["session_cpu_s"].get<double>())
        << Format(" = %.2f cores\n", row["session_cpu_s"].get<double>() / row["wall_s"].get<double>());
    out << "    units done at";
    for (const json& at : row["units_done_at_s"]) out << Format(" %.1f", at.get<double>());
    out << " s\n";
  }
  out << Format("  speed-up 2 vs 1 worker:   %8.2f ×\n", experiment["speed_up"].get<double>());
  const json& run = experiment["foid_run"];
  out << Format("  foid run (one process)   %8.2f s process wall", run["wall_s"].get<double>())
      << Format(" (%.2f s in RunJob),", run["job_s"].get<double>())
      << Format(" %.2f s CPU\n", run["cpu_s"].get<double>());
  const json& pair = experiment["foid_run_pair"];
  out << Format("  2 × foid run at once      %8.2f s until both ended", pair["wall_s"].get<double>())
      << Format(", %.2f s CPU", pair["cpu_s"].get<double>())
      << Format(": the machine's own 2-process speed-up now %.2f ×\n",
                experiment["machine_speed_up"].get<double>());
}

json RunBench(const BenchOptions& options) {
  json report = {{"domain", options.domain},
                 {"cores", std::thread::hardware_concurrency()},
                 {"temporary_root", options.temporary_root},
                 {"temporary_file_system", foid::bench::FileSystemType(options.temporary_root)},
                 {"load_average_start", foid::bench::LoadAverage()},
                 {"options",
                  {{"jobs", options.design_jobs},
                   {"calls", options.round_trips},
                   {"warm_up_calls", options.warm_up_calls},
                   {"runs_per_unit", options.runs_per_unit}}}};
  report["round_trips"] = foid::bench::MeasureLatency(options);
  report["design_throughput"] = foid::bench::MeasureDesignJobs(options);
  if (!options.skip_experiment) report["experiment"] = foid::bench::MeasureExperiments(options);
  report["load_average_end"] = foid::bench::LoadAverage();
  return report;
}

}  // namespace

int main(int argc, char** argv) {
  BenchOptions options;
  if (const char* tmpdir = std::getenv("TMPDIR"); tmpdir && *tmpdir) options.temporary_root = tmpdir;
  CLI::App app{"foid_service_bench: round trips, design-job throughput and experiment time of "
               "foidd over loopback DDS, each on a foidd child of its own"};
  app.add_option("--jobs", options.design_jobs, "design jobs per throughput run")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--calls", options.round_trips, "timed health and status calls each")
      ->check(CLI::Range(1, 10000000))->capture_default_str();
  app.add_option("--warm-up", options.warm_up_calls, "untimed calls before them")
      ->check(CLI::Range(0, 100000))->capture_default_str();
  app.add_option("--runs-per-unit", options.runs_per_unit, "foidd --runs-per-unit (0: its default)")
      ->check(CLI::Range(0, 1000000))->capture_default_str();
  app.add_option("--domain", options.domain, "DDS domain id of the foidd children")
      ->check(CLI::Range(0, 232))->capture_default_str();
  app.add_option("--start-timeout", options.start_timeout_s, "s for foidd to answer health")
      ->capture_default_str();
  app.add_option("--job-timeout", options.job_timeout_s, "s for any one measurement's jobs")
      ->capture_default_str();
  app.add_option("--tmp", options.temporary_root, "where the databases go (default $TMPDIR or /tmp)");
  app.add_option("--foidd", options.foidd, "the foidd executable")->capture_default_str();
  app.add_flag("--skip-experiment", options.skip_experiment, "leave out the 100-run experiment");
  app.add_flag("--json", options.json_output, "print one JSON document instead of the table");
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGINT, foid::bench::RequestStop);
  std::signal(SIGTERM, foid::bench::RequestStop);
  std::signal(SIGPIPE, SIG_IGN);
  setenv("CYCLONEDDS_URI", "file://" FOID_CYCLONEDDS_LOOPBACK_XML, /*overwrite=*/1);

  json report;
  try {
    report = RunBench(options);
  } catch (const std::exception& error) {
    std::cerr << "foid_service_bench: error: " << error.what() << "\n";
    return 1;
  }
  if (options.json_output) {
    std::cout << report.dump(2) << "\n";
  } else {
    PrintTable(report, std::cout);
  }
  bool clean = true;
  for (const json& row : report["design_throughput"]["runs"])
    clean = clean && row["failed"] == 0 && row["done"] == row["jobs"];
  if (!clean) std::cerr << "foid_service_bench: some design jobs did not end done\n";
  return clean ? 0 : 1;
}
