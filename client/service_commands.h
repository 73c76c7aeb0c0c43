#pragma once

#include <string>
#include <vector>

#include "client/service_connection.h"

namespace foid::client {

/// The command line of the service commands (`foid submit|status|wait|result|list|query|
/// cancel|health`), filled in by CLI11 in main.cc.
struct ServiceCommandOptions {
  ConnectionOptions connection;
  bool json_output = false;
  std::string spec_path;  ///< submit
  std::string data_path;  ///< submit: identify data from CSV
  std::string columns;    ///< submit: --columns u=NAME,y=NAME of that CSV (or of data.csv)
  bool wait = false;      ///< submit --wait
  bool spread = false;    ///< submit --spread: "placement": {"spread": true}
  std::string job_id;     ///< status, wait, result, cancel
  double max_wait_s = 0;  ///< wait: give up after this long (0 = never)
  std::string request_id; ///< submit: resend an earlier submit idempotently
  // list / query
  std::string kind, status, objective;
  std::vector<std::string> where;
  int limit = 20;
  int offset = 0;
  bool include_results = false;
  bool include_parts = false;  ///< list, query: the parts of spread experiments too
  // prune, backup (client/maintenance_commands.cc)
  double older_than_days = 0;  ///< prune --older-than DAYS
  bool yes = false;            ///< prune --yes: remove (else a dry run)
  std::string backup_file;     ///< backup FILE, a path on the daemon's machine
  // export
  std::string format;     ///< csv, json or mat
  std::string out_path;   ///< the file (json, mat) or directory (csv) to write
};

/// Prints a reply that is not a success through PrintErrorDocument (client/error_printer.h)
/// and returns the exit code of its status.
int ReportFailure(const ServiceCommandOptions& options, const ServiceReply& reply);

/// Follows a job until it ends (a progress bar on a terminal), without printing its result:
/// kExitSuccess once it has ended (done, failed or cancelled), else the exit code of why not
/// (--max-wait passed, a status call refused).
int WaitForJobEnd(const ServiceCommandOptions& options, ServiceConnection& connection,
                  const std::string& job_id);

/// Each returns the process exit code (client/exit_codes.h) and prints text, or JSON with
/// --json; errors name the field and the rule. A CommandError (NoDaemonError, …) propagates to
/// main.
int SubmitCommand(const ServiceCommandOptions& options);
int StatusCommand(const ServiceCommandOptions& options);
int WaitCommand(const ServiceCommandOptions& options);
int ResultCommand(const ServiceCommandOptions& options);
int ListCommand(const ServiceCommandOptions& options);
int QueryCommand(const ServiceCommandOptions& options);
int CancelCommand(const ServiceCommandOptions& options);
int HealthCommand(const ServiceCommandOptions& options);
int PruneCommand(const ServiceCommandOptions& options);
int BackupCommand(const ServiceCommandOptions& options);

}  // namespace foid::client
