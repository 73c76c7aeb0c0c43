// foid_store_query_bench — how long do `foid list` and `foid query` take on a large database?
//
// Opens an existing job database read-only (one that foid_store_size_bench --keep left, or a
// copy of a foidd's) and times what foidd does for each request: StoredJobs::Query for the page
// (20 jobs, parts left out, as foid sends it) and StoredJobs::Count for its total. Each filter
// is run --rounds times after one unmeasured run (which brings the pages it reads into SQLite's
// cache and the kernel's, as on a daemon that serves lists); the median and the slowest are
// printed in milliseconds. The filters cover every indexed column: the no-filter `foid list`,
// each state, kind, objective, an alpha range, a power range and a creation window, each
// once with matches and once without (a rare value is the worst case of an index left out:
// the page is then filled by scanning the whole history).
//
//   build/bench/foid_store_query_bench --db PATH [--rounds N] [--json]

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "server/store/job_store.h"

namespace {

using nlohmann::json;
using foid::store::JobFilter;
using foid::store::JobState;
using foid::JobKind;

struct NamedFilter {
  std::string name;  // the foid command line it stands for
  JobFilter filter;
};

std::vector<NamedFilter> Filters(double newest) {
  const auto with = [](JobFilter filter) {
    filter.include_parts = false;  // as `foid list` and `foid query` send it
    return filter;
  };
  return {
      {"foid list", with({})},
      {"foid list --status queued", with({.state = JobState::kQueued})},
      {"foid list --status running", with({.state = JobState::kRunning})},
      {"foid list --status done", with({.state = JobState::kDone})},
      {"foid list --status failed", with({.state = JobState::kFailed})},
      {"foid list --kind simulate", with({.kind = JobKind::kSimulate})},
      {"foid list --kind design", with({.kind = JobKind::kDesign})},
      {"foid query --where alpha>=0.85,alpha<=0.95", with({.alpha_min = 0.85, .alpha_max = 0.95})},
      {"foid query --where alpha>=1.5,alpha<=1.6", with({.alpha_min = 1.5, .alpha_max = 1.6})},
      {"foid query --objective D", with({.objective = "D"})},
      {"foid query --where power_bound>=1,power_bound<=2",
       with({.power_bound_min = 1.0, .power_bound_max = 2.0})},
      {"foid query --where created>=(a minute ago)", with({.created_after = newest - 60})},
      {"foid list --offset 50000", with({.limit = 20, .offset = 50'000})},
  };
}

// The newest job's creation time, so that a window of the last minute holds jobs.
double NewestCreatedAt(foid::store::JobStore& store) {
  const std::vector<foid::store::JobRecord> newest = store.jobs().Query({.limit = 1});
  return newest.empty() ? 0.0 : newest.front().created_at;
}

struct Timing {
  double median_ms, max_ms;
  std::size_t jobs;
  int total;
};

Timing Measure(foid::store::JobStore& store, const JobFilter& filter, int rounds) {
  std::size_t jobs = store.jobs().Query(filter).size();
  int total = store.jobs().Count(filter);
  std::vector<double> milliseconds;
  for (int round = 0; round < rounds; ++round) {
    const auto start = std::chrono::steady_clock::now();
    jobs = store.jobs().Query(filter).size();
    total = store.jobs().Count(filter);
    milliseconds.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
  }
  std::sort(milliseconds.begin(), milliseconds.end());
  return {milliseconds[milliseconds.size() / 2], milliseconds.back(), jobs, total};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"foid_store_query_bench: list and query times on an existing job database"};
  std::string path;
  int rounds = 21;
  bool as_json = false;
  app.add_option("--db", path, "the job database to read (opened read-only)")->required();
  app.add_option("--rounds", rounds, "timed runs of each filter")->check(CLI::Range(1, 10'000));
  app.add_flag("--json", as_json, "print one JSON document");
  CLI11_PARSE(app, argc, argv);

  auto store = foid::store::JobStore::OpenReadOnly(path);
  json rows = json::array();
  for (const NamedFilter& named : Filters(NewestCreatedAt(store))) {
    const Timing timing = Measure(store, named.filter, rounds);
    rows.push_back({{"request", named.name},
                    {"median_ms", timing.median_ms},
                    {"max_ms", timing.max_ms},
                    {"jobs", timing.jobs},
                    {"total", timing.total}});
    if (!as_json) {
      std::cout << std::left << std::setw(48) << named.name << std::right << std::fixed
                << std::setprecision(2) << std::setw(9) << timing.median_ms << " ms median"
                << std::setw(9) << timing.max_ms << " ms max  " << timing.jobs << " of "
                << timing.total << " jobs\n";
    }
  }
  if (as_json) {
    std::cout << json{{"database", path}, {"rounds", rounds}, {"requests", rows}}.dump(2) << "\n";
  }
  return 0;
}
