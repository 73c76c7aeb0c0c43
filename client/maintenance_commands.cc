// `foid prune` and `foid backup`: the daemon's database, looked after from the command line
// (docs/client.md "Prune and back up").
#include <filesystem>
#include <iostream>

#include "client/counted_noun.h"
#include "client/exit_codes.h"
#include "client/service_commands.h"

namespace foid::client {
namespace {

using nlohmann::json;
using transport::ReplyStatus;

void PrintJobs(const json& jobs, std::ostream& out) {
  for (const json& job : jobs) {
    out << "  " << job["job"].get<std::string>() << "  " << job["kind"].get<std::string>() << "  "
        << job["state"].get<std::string>() << "  finished " << job["finished_at"].get<std::string>()
        << "\n";
  }
}

}  // namespace

int PruneCommand(const ServiceCommandOptions& options) {
  json body = {{"older_than_days", options.older_than_days}, {"dry_run", !options.yes}};
  if (!options.status.empty()) body["status"] = options.status;
  if (!options.kind.empty()) body["kind"] = options.kind;
  ServiceConnection connection(options.connection);
  // A removal goes in batches of up to 1000 jobs (one transaction each) until none is left; a
  // dry run lists the first batch.
  json jobs = json::array();
  bool more = false;
  do {
    const ServiceReply reply = connection.Call("prune", body);
    if (reply.status != ReplyStatus::kOk) return ReportFailure(options, reply);
    for (const json& job : reply.body["jobs"]) jobs.push_back(job);
    more = reply.body["more"].get<bool>();
  } while (options.yes && more);
  if (options.json_output) {
    std::cout << json{{"dry_run", !options.yes}, {"older_than_days", options.older_than_days},
                      {"jobs", jobs}, {"more", !options.yes && more}}
                     .dump(2)
              << "\n";
    return kExitSuccess;
  }
  const std::string count = CountedNoun(static_cast<long long>(jobs.size()), "job");
  if (options.yes) {
    std::cout << "removed " << count << " (their space is given back to the file system)\n";
  } else {
    std::cout << "would remove " << count << (more ? " and more" : "")
              << " (a dry run: add --yes to remove them)\n";
  }
  PrintJobs(jobs, std::cout);
  return kExitSuccess;
}

int BackupCommand(const ServiceCommandOptions& options) {
  ServiceConnection connection(options.connection);
  const ServiceReply reply = connection.Call("backup", {{"file", options.backup_file}});
  if (reply.status != ReplyStatus::kOk) return ReportFailure(options, reply);
  if (options.json_output) {
    std::cout << reply.body.dump(2) << "\n";
  } else {
    std::cout << "foidd wrote " << reply.body["file"].get<std::string>() << " ("
              << reply.body["bytes"].get<long long>() << " bytes, "
              << reply.body["seconds"].get<double>() << " s) on its machine\n";
  }
  return kExitSuccess;
}

}  // namespace foid::client
