// foid_store_size_bench — how large is the database after N small finished jobs?
//
// Each job is what foidd stores for a 20-sample simulation (exact recursion) submitted by a
// client, as foid_finished_jobs_bench sends them: its spec and unit as admission prepares them
// (AdmitJob), the unit's output and the job's result as the worker and the scheduler produce
// them (RunJobUnit, MergeJobUnits, the job id and timing added). kDistinctJobs of them are
// computed with their own noise and input seeds and stored in turn, through the JobStore
// calls the daemon makes (jobs().Submit, units().ClaimNext, units().Complete, jobs().Finish),
// without DDS or workers, so that 10^5 jobs take minutes. The database (one SQLite file, its WAL
// checkpointed away when the store closes) is measured after the last job, and every N/10
// jobs on the way.
//
//   build/bench/foid_store_size_bench [--jobs N] [--db PATH] [--keep] [--json]
//
// --db puts the file elsewhere than a fresh temporary folder (its disk decides the speed, not
// the size); --keep leaves it there for the sqlite3 shell (e.g. its dbstat table).

#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/job/experiment_units.h"
#include "core/job/job_spec.h"
#include "server/job_admission.h"
#include "server/store/job_store.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Enough different documents that no two neighbouring rows repeat; each is compressed on its
// own, so more would not change the size.
constexpr int kDistinctJobs = 64;

// examples/simulate_alpha_0.9.json at 20 samples, exact recursion: the small job of
// foid_finished_jobs_bench.
json SmallSimulation(int seed) {
  return {{"kind", "simulate"},
          {"plant", {{"gain", 1.0}, {"time_constant", 1.0}, {"alpha", 0.9}}},
          {"model_ora", {{"band", {0.1, 100.0}}, {"pairs", 1}}},
          {"sampling_time", 0.05},
          {"samples", 20},
          {"noise_variance", 0.1},
          {"noise_seed", seed},
          {"input", {{"type", "white"}, {"power", 1000.0}, {"seed", 1000 + seed}}},
          {"simulation", {{"method", "exact"}}}};
}

struct StoredJob {
  foid::store::NewJob job;
  std::vector<std::string> unit_outputs;
  json result;  // without "job" and "timing", which each stored copy gets
};

StoredJob ComputeJob(int seed) {
  const json spec_document = SmallSimulation(seed);
  StoredJob stored{foid::server::AdmitJob(spec_document, "", "", {}), {}, {}};
  const foid::JobSpec spec = foid::ParseJobSpec(spec_document);
  std::vector<json> outputs;
  for (const std::string& payload : stored.job.units) {
    outputs.push_back(foid::RunJobUnit(spec, foid::JobUnitFromJson(json::parse(payload))));
    stored.unit_outputs.push_back(outputs.back().dump());
  }
  stored.result = foid::ToJson(foid::MergeJobUnits(spec, outputs));
  return stored;
}

// A request or client id as foid makes them: a random UUID's 36 characters.
std::string UuidLike(long serial, char tag) {
  char text[64];
  std::snprintf(text, sizeof text, "%08lx-%c000-4000-8000-%012lx", serial, tag, serial * 7919);
  return text;
}

double Megabytes(const fs::path& file) {
  std::error_code missing;
  const auto bytes = fs::file_size(file, missing);
  return missing ? 0.0 : static_cast<double>(bytes) / 1e6;
}

double DatabaseMegabytes(const std::string& path) {
  return Megabytes(path) + Megabytes(path + "-wal");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"foid_store_size_bench: the job database's size after N small finished jobs"};
  long jobs = 100'000;
  std::string path;
  bool keep = false, as_json = false;
  app.add_option("--jobs", jobs, "finished jobs to store")->check(CLI::Range(1L, 10'000'000L));
  app.add_option("--db", path, "database file to create (default: in a new temporary folder)");
  app.add_flag("--keep", keep, "leave the database file in place");
  app.add_flag("--json", as_json, "print one JSON document");
  CLI11_PARSE(app, argc, argv);

  fs::path folder;
  if (path.empty()) {
    std::string pattern = (fs::temp_directory_path() / "foid-store-size-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    folder = pattern;
    path = (folder / "foid.sqlite").string();
  } else if (fs::exists(path)) {
    std::cerr << "foid_store_size_bench: --db " << path << " exists; give a new file\n";
    return 2;
  }

  std::vector<StoredJob> distinct;
  for (int seed = 1; seed <= kDistinctJobs; ++seed) distinct.push_back(ComputeJob(seed));

  const auto start = std::chrono::steady_clock::now();
  json samples = json::array();
  {
    auto store = foid::store::JobStore::Open(path);
    for (long serial = 0; serial < jobs; ++serial) {
      StoredJob& source = distinct[static_cast<std::size_t>(serial % kDistinctJobs)];
      source.job.request_id = UuidLike(serial, 'a');
      source.job.client_id = UuidLike(serial % 8, 'c');
      const std::string id = store.jobs().Submit(source.job).job.id;
      for (const std::string& output : source.unit_outputs) {
        const auto unit = store.units().ClaimNext();
        store.units().Complete(unit->job_id, unit->index, output);
      }
      json result = source.result;
      result["job"] = id;
      result["timing"] = {{"seconds", 0.013667345046997}, {"queued_seconds", 0.018421173095703},
                          {"units", source.unit_outputs.size()}};
      store.jobs().Finish(id, foid::store::JobState::kDone, result.dump(), "");
      if ((serial + 1) % std::max(1L, jobs / 10) == 0 && serial + 1 < jobs) {
        samples.push_back({{"jobs", serial + 1}, {"megabytes", DatabaseMegabytes(path)}});
        if (!as_json)
          std::cout << "after " << serial + 1 << " jobs: " << std::fixed << std::setprecision(1)
                    << samples.back()["megabytes"].get<double>() << " MB\n"
                    << std::flush;
      }
    }
  }  // closing the last connection checkpoints the WAL into the file and removes it
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double megabytes = DatabaseMegabytes(path);
  samples.push_back({{"jobs", jobs}, {"megabytes", megabytes}});
  const double bytes_per_job = megabytes * 1e6 / static_cast<double>(jobs);
  if (as_json) {
    std::cout << json{{"jobs", jobs},
                      {"megabytes", megabytes},
                      {"bytes_per_job", bytes_per_job},
                      {"seconds", seconds},
                      {"samples", samples}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << jobs << " jobs: " << std::fixed << std::setprecision(1) << megabytes << " MB ("
              << std::setprecision(0) << bytes_per_job << " bytes a job), stored in "
              << std::setprecision(1) << seconds << " s\n";
  }
  if (keep) {
    std::cerr << "database kept: " << path << "\n";
  } else if (!folder.empty()) {
    fs::remove_all(folder);
  } else {
    fs::remove(path);
  }
  return 0;
}
